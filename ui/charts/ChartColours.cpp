#include "charts/ChartColours.h"

#include <iterator>

namespace loft::ui {

namespace {

// Material Design shades, chosen so that the contract in the header holds (the branches and the
// deployments take the hues the curves and events leave free: purple, teal, pink, olive; wine,
// light blue, indigo).
const QColor kBranches[] = {QColor(0x8e, 0x24, 0xaa), QColor(0x00, 0x79, 0x6b), QColor(0xd8, 0x1b, 0x60),
                            QColor(0x9e, 0x9d, 0x24)};
const QColor kDeployments[] = {QColor(0x88, 0x0e, 0x4f), QColor(0x29, 0xb6, 0xf6), QColor(0x1a, 0x23, 0x7e)};

} // namespace

QColor chartColour(ChartColour role)
{
    switch (role) {
    case ChartColour::MainCurve: return QColor(25, 90, 170);
    case ChartColour::Velocity: return QColor(40, 150, 70);
    case ChartColour::Acceleration: return QColor(200, 120, 30);
    case ChartColour::SecondColumn: return QColor(200, 90, 20);
    case ChartColour::Ignition: return QColor(255, 170, 0);
    case ChartColour::Burnout: return QColor(230, 120, 0);
    case ChartColour::Separation: return QColor(90, 90, 90);
    case ChartColour::Apogee: return QColor(200, 30, 30);
    case ChartColour::GroundHit: return QColor(60, 60, 60);
    case ChartColour::Landing: return QColor(200, 30, 30);
    case ChartColour::LaunchSite: return QColor(30, 30, 30);
    case ChartColour::EllipseInner: return QColor(46, 125, 50);
    case ChartColour::EllipseMiddle: return QColor(230, 120, 0);
    case ChartColour::EllipseOuter: return QColor(198, 40, 40);
    case ChartColour::Count: break;
    }
    return QColor(Qt::black);
}

QColor branchColour(size_t k)
{
    return kBranches[k % std::size(kBranches)];
}

QColor deploymentColour(size_t k)
{
    return kDeployments[k % std::size(kDeployments)];
}

size_t branchColourCount()
{
    return std::size(kBranches);
}

size_t deploymentColourCount()
{
    return std::size(kDeployments);
}

} // namespace loft::ui
