#pragma once
// The one palette of the flight and dispersion charts: the main branch's curves, each kind of
// event marker, each recovery device's deployment markers, each separated branch, the launch
// site and the dispersion ellipses. One home, so that no two things a chart shows side by side
// get one colour from two places that do not know of each other (a booster's altitude curve was
// the drogue's deployment purple). The contract, checked by tests/ui/charts/test_chart_colours:
// every branch colour and every deployment colour is at least kMinColourDifference (CIE 1976
// Delta E*ab, sRGB D65) from every other colour of this palette; the roles may share colours
// among themselves (the main landing is the apogee's red: different charts).
#include <QColor>

#include <cstddef>

namespace loft::ui {

enum class ChartColour {
    MainCurve,      // the main branch's altitude, track, trajectory; the measured altitude, dashed
    Velocity,       // vertical velocity (and the measured one, dashed)
    Acceleration,   // vertical acceleration
    SecondColumn,   // the "any column" chart's right-hand column
    Ignition, Burnout, Separation, Apogee, GroundHit,  // event markers
    Landing,        // the main branch's landing point on the ground track
    LaunchSite,
    EllipseInner, EllipseMiddle, EllipseOuter,  // the dispersion chart's 1, 2, 3 sigma ellipses
    Count
};
QColor chartColour(ChartColour role);

// Separated branch k (FlightResult::branches, MonteCarloResult::branchNames order), in every
// chart that shows a staged flight's branches.
QColor branchColour(size_t k);
// The deployment markers of the k-th recovery device (in the order of the flight's events).
QColor deploymentColour(size_t k);
// How many branch and deployment colours there are before they repeat.
size_t branchColourCount();
size_t deploymentColourCount();

// The least CIE76 Delta E between a branch or deployment colour and any other colour here: well
// above the 2.3 of a just noticeable difference (Sharma, Digital Color Imaging Handbook, 2003),
// as a thin line or a 10-pixel dot needs.
constexpr double kMinColourDifference = 25;

} // namespace loft::ui
