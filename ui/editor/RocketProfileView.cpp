#include "editor/RocketProfileView.h"

#include "widgets/UnitSystem.h"
#include "model/FinSet.h"
#include "model/MotorConfigurations.h"
#include "model/PodSet.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace loft::ui {

namespace {

using Frame = RocketProfileView::Frame;

double maxFinExtent(const RocketGeometry& g)
{
    double e = g.referenceRadius_m;
    for (const auto& f : g.fins)
        e = std::max(e, f.bodyRadius_m + f.planform.span_m);
    for (const auto& pod : g.pods) {
        for (const auto& s : pod.body)
            e = std::max({e, pod.radialDistance_m + s.foreRadius_m, pod.radialDistance_m + s.aftRadius_m});
        for (const auto& f : pod.fins)
            e = std::max(e, pod.radialDistance_m + f.bodyRadius_m + f.planform.span_m);
        for (const auto& t : pod.tubeFins)
            e = std::max(e, pod.radialDistance_m + t.axisDistance_m() + t.outerRadius_m);
    }
    for (const auto& t : g.tubeFins)
        e = std::max(e, t.axisDistance_m() + t.outerRadius_m);
    return e;
}

// The side view is seen from roll angle 270 degrees (the aft view's left, which puts the nose on
// the left): a fin, tube or pod instance at roll angle phi is nearer the viewer than the axis it
// sits on when sin(phi) < 0. Each is drawn in the pass its depth gives: Behind before the body
// it sits on (the body covers it), Front after it (it covers the body).
enum class Pass { Behind, Front };
Pass passOf(double phi)
{
    return std::sin(phi) < -1e-9 ? Pass::Front : Pass::Behind;
}

// Tube k of a set at roll angle roll + angle + 2 pi k / n from the top (`roll`: the pod instance's
// it sits on): seen from the side its axis is d cos(phi) above the axis of the body it sits on
// (which lies `axis` above the rocket's); the ones turned away are lighter and drawn first.
void drawTubeFins(QPainter& p, const Frame& f, const std::vector<TubeFinGeometry>& tubes, Pass pass,
                  double axis = 0, double roll = 0)
{
    p.setPen(QPen(QColor(40, 50, 70), 1.2));
    for (const auto& t : tubes) {
        const int n = std::max(1, t.count);
        std::vector<double> phis;
        for (int k = 0; k < n; ++k)
            if (const double phi = roll + t.angle_rad + 2 * M_PI * k / n; passOf(phi) == pass)
                phis.push_back(phi);
        std::sort(phis.begin(), phis.end(), [](double a, double b) { return std::sin(a) * std::sin(a) > std::sin(b) * std::sin(b); });
        for (double phi : phis) {
            const double y = axis + t.axisDistance_m() * std::cos(phi);
            const int shade = static_cast<int>(170 + 60 * std::abs(std::sin(phi)));
            p.setBrush(QColor(shade - 40, shade - 20, shade));
            p.drawRect(QRectF(f.at(t.x_m, y + t.outerRadius_m), f.at(t.x_m + t.length_m, y - t.outerRadius_m)));
        }
    }
}

// A body of revolution whose axis lies `axis` above the rocket's (0: the rocket's own body).
void drawBody(QPainter& p, const Frame& f, const std::vector<BodySegment>& body, double axis = 0)
{
    QPolygonF top, bottom;
    for (const auto& s : body) {
        const int n = s.isCylinder() ? 1 : 48;
        for (int i = 0; i <= n; ++i) {
            const double xl = s.length_m * i / n;
            top << f.at(s.x0_m + xl, axis + s.radiusAt(xl));
            bottom << f.at(s.x0_m + xl, axis - s.radiusAt(xl));
        }
    }
    QPolygonF outline = top;
    for (int i = bottom.size() - 1; i >= 0; --i)
        outline << bottom[i];
    p.setPen(QPen(QColor(40, 50, 70), 1.6));
    p.setBrush(QColor(226, 233, 243));
    p.drawPolygon(outline);
    // Joints between parts.
    p.setPen(QPen(QColor(40, 50, 70), 1.0));
    for (size_t i = 1; i < body.size(); ++i) {
        const auto& s = body[i];
        const double r = s.foreRadius_m;
        p.drawLine(f.at(s.x0_m, axis + r), f.at(s.x0_m, axis - r));
    }
}

// Fin k of a set at roll angle roll + rotation_rad + 2 pi k / n from the top (`roll`: the pod
// instance's it sits on) shows its span times |cos| of that angle, on the body whose axis lies
// `axis` above the rocket's, drawn in the Behind pass: its root on the body's outline, none of it
// over the body. A fin seen edge-on (its projected span less than its thickness) shows its
// thickness along its chords: over the body when it points at the viewer (the Front pass), behind
// it otherwise.
void drawFins(QPainter& p, const Frame& f, const std::vector<FinGeometry>& fins, Pass pass, double axis = 0,
              double roll = 0)
{
    p.setPen(QPen(QColor(40, 50, 70), 1.4));
    for (const auto& fin : fins) {
        const int n = std::max(1, fin.count);
        const double rotation = std::isfinite(fin.rotation_rad) ? fin.rotation_rad : 0.0;
        for (int k = 0; k < n; ++k) {
            const double phi = roll + rotation + 2 * M_PI * k / n;
            const double c = std::cos(phi);
            if (std::abs(c) * fin.planform.span_m <= fin.thickness_m || std::abs(c) < 1e-3) {
                if (passOf(phi) != pass || fin.planform.points.empty())
                    continue;
                double x0 = INFINITY, x1 = -INFINITY;
                for (const auto& pt : fin.planform.points) {
                    x0 = std::min(x0, pt.first);
                    x1 = std::max(x1, pt.first);
                }
                const double r0 = c * fin.bodyRadius_m, r1 = c * (fin.bodyRadius_m + fin.planform.span_m);
                const double half = 0.5 * fin.thickness_m * std::abs(std::sin(phi));
                p.setBrush(QColor(130, 150, 170));
                p.drawRect(QRectF(f.at(fin.xRootLeadingEdge_m + x0, axis + std::max(r0, r1) + half),
                                  f.at(fin.xRootLeadingEdge_m + x1, axis + std::min(r0, r1) - half)));
                continue;
            }
            if (pass != Pass::Behind)
                continue;
            const double sign = c > 0 ? 1 : -1;
            QPolygonF poly;
            for (const auto& pt : fin.planform.points)
                poly << f.at(fin.xRootLeadingEdge_m + pt.first, axis + sign * (fin.bodyRadius_m + pt.second * std::abs(c)));
            // Fins seen at an angle are lighter, as if further away.
            const int shade = static_cast<int>(170 + 60 * (1 - std::abs(c)));
            p.setBrush(QColor(shade - 40, shade - 20, shade));
            p.drawPolygon(poly);
        }
    }
}

// Pod and booster sets beside the body, the instances of one depth pass (the far ones and those
// above and below the body before it, the near ones after it): instance i at roll angle phi_i
// from the top (PodGeometry::instanceAngle_rad, as in the view from aft) seen from the side has
// its axis d cos(phi_i) above the rocket's, and its fins and tube fins turned with it, each
// behind or over its own body by its own depth; the ones turned away are drawn first (as the
// tube fins).
void drawPods(QPainter& p, const Frame& f, const RocketGeometry& g, Pass pass)
{
    struct Instance {
        const PodGeometry* pod;
        double phi;
    };
    std::vector<Instance> all;
    for (const auto& pod : g.pods)
        for (int i = 0; i < std::max(1, pod.instances); ++i)
            if (passOf(pod.instanceAngle_rad(i)) == pass)
                all.push_back({&pod, pod.instanceAngle_rad(i)});
    std::stable_sort(all.begin(), all.end(), [](const Instance& a, const Instance& b) {
        return std::sin(a.phi) * std::sin(a.phi) > std::sin(b.phi) * std::sin(b.phi);
    });
    for (const Instance& in : all) {
        const double axis = in.pod->radialDistance_m * std::cos(in.phi);
        drawTubeFins(p, f, in.pod->tubeFins, Pass::Behind, axis, in.phi);
        drawFins(p, f, in.pod->fins, Pass::Behind, axis, in.phi);
        if (!in.pod->body.empty())
            drawBody(p, f, in.pod->body, axis);
        drawTubeFins(p, f, in.pod->tubeFins, Pass::Front, axis, in.phi);
        drawFins(p, f, in.pod->fins, Pass::Front, axis, in.phi);
    }
}

void drawGuides(QPainter& p, const Frame& f, const RocketGeometry& g)
{
    p.setPen(QPen(QColor(40, 50, 70), 1.0));
    p.setBrush(QColor(160, 160, 160));
    const double h = std::max(0.004, 0.12 * g.referenceRadius_m);
    for (const auto& pr : g.protuberances) {
        // On top of the body at its position (the guide's own radius is small next to the body).
        const double r = [&] {
            for (const auto& s : g.body)
                if (pr.x_m >= s.x0_m && pr.x_m <= s.x0_m + s.length_m)
                    return s.radiusAt(pr.x_m - s.x0_m);
            return g.referenceRadius_m;
        }();
        if (pr.kind == Protuberance::Lug) {
            p.drawRect(QRectF(f.at(pr.x_m, r + h), f.at(pr.x_m + pr.length_m, r)));
        } else {
            const int n = std::max(1, pr.count);
            const double w = std::max(0.006, 0.5 * h);
            for (int i = 0; i < n; ++i) {
                const double x = pr.x_m + (n > 1 ? pr.length_m * i / (n - 1) : 0);
                p.drawRect(QRectF(f.at(x - w / 2, r + h), f.at(x + w / 2, r)));
            }
        }
    }
}

void drawInternals(QPainter& p, const Frame& f, const DesignAnalysis& a)
{
    p.setBrush(Qt::NoBrush);
    for (const auto& part : a.internals) {
        QColor c(120, 90, 50);
        if (part.type == ComponentType::Parachute || part.type == ComponentType::Streamer)
            c = QColor(200, 70, 40);
        else if (part.type == ComponentType::MassComponent)
            c = QColor(80, 80, 80);
        p.setPen(QPen(c, 1.1, Qt::DashLine));
        const double y = part.centreY_m;
        const QRectF outer(f.at(part.x0_m, y + part.outerRadius_m), f.at(part.x0_m + part.length_m, y - part.outerRadius_m));
        if (part.type == ComponentType::Parachute || part.type == ComponentType::Streamer) {
            p.drawRoundedRect(outer, outer.height() / 4, outer.height() / 4);
        } else {
            p.drawRect(outer);
        }
        if (part.type == ComponentType::MassComponent) {
            p.drawLine(outer.topLeft(), outer.bottomRight());
            p.drawLine(outer.bottomLeft(), outer.topRight());
        }
        if (part.innerRadius_m > 0 && part.type == ComponentType::InnerTube) {
            p.drawLine(f.at(part.x0_m, y + part.innerRadius_m), f.at(part.x0_m + part.length_m, y + part.innerRadius_m));
            p.drawLine(f.at(part.x0_m, y - part.innerRadius_m), f.at(part.x0_m + part.length_m, y - part.innerRadius_m));
        }
    }
}

// `asBuilt`: a position of the shown configuration's rocket in the rocket as built
// (RocketProfileView::asBuiltX_m); the motor moves with the stage its middle lies in.
void drawMotor(QPainter& p, const Frame& f, const DesignAnalysis::ShownMotor& m,
               const std::function<double(double)>& asBuilt)
{
    if (m.length_m <= 0)
        return;
    const double middle = m.foreX_m + 0.5 * m.length_m;
    const double x = asBuilt(middle) - 0.5 * m.length_m;
    const QRectF r(f.at(x, m.centreY_m + m.radius_m), f.at(x + m.length_m, m.centreY_m - m.radius_m));
    p.setPen(QPen(QColor(60, 60, 60), 1.0));
    p.setBrush(QColor(110, 110, 110, 170));
    p.drawRect(r);
    p.save();
    p.setPen(Qt::white);
    QFont font = p.font();
    font.setPointSizeF(std::max(6.0, std::min(9.0, r.height() * 0.45)));
    p.setFont(font);
    p.drawText(r, Qt::AlignCenter, m.name);
    p.restore();
}

// CG: the usual quartered circle; CP: a circle with a dot (OpenRocket's markers).
void drawMarkers(QPainter& p, const Frame& f, const DesignAnalysis& a, const std::function<double(double)>& asBuilt)
{
    const double rad = 9;
    const QPointF cg = f.at(asBuilt(a.stability.cg_m), 0);
    p.setPen(QPen(QColor(20, 60, 160), 1.6));
    p.setBrush(Qt::white);
    p.drawEllipse(cg, rad, rad);
    p.setBrush(QColor(20, 60, 160));
    const QRectF box(cg.x() - rad, cg.y() - rad, 2 * rad, 2 * rad);
    p.drawPie(box, 0, 90 * 16);
    p.drawPie(box, 180 * 16, 90 * 16);

    const QPointF cp = f.at(asBuilt(a.stability.cp_m), 0);
    p.setPen(QPen(QColor(200, 30, 30), 1.6));
    p.setBrush(Qt::white);
    p.drawEllipse(cp, rad, rad);
    p.setBrush(QColor(200, 30, 30));
    p.drawEllipse(cp, 3.5, 3.5);
}

// From aft, the screen direction of roll angle phi: measured from the top, as the fins' roll
// angles and the rail guides on top are.
QPointF fromTop(double phi)
{
    return {std::sin(phi), -std::cos(phi)};
}

// Seen from aft: a body's largest section, and its aft end's when smaller, centred at c; pale
// and dashed when its stage is switched off.
void drawAftBody(QPainter& p, QPointF c, double s, double radius, double aftRadius, bool off = false)
{
    p.setPen(off ? QPen(QColor(150, 155, 165), 1.0, Qt::DashLine) : QPen(QColor(40, 50, 70), 1.4));
    p.setBrush(off ? QColor(240, 241, 244) : QColor(226, 233, 243));
    p.drawEllipse(c, radius * s, radius * s);
    p.setBrush(Qt::NoBrush);
    if (aftRadius > 0 && aftRadius < radius)
        p.drawEllipse(c, aftRadius * s, aftRadius * s);
}

// Tube fins seen from aft: rings at their axes (as in the side view), turned by `roll`.
void drawAftTubeFins(QPainter& p, QPointF c, double s, const std::vector<TubeFinGeometry>& sets, double roll)
{
    p.setPen(QPen(QColor(40, 50, 70), 1.4));
    p.setBrush(Qt::NoBrush);
    for (const auto& t : sets)
        for (int k = 0; k < std::max(1, t.count); ++k) {
            const double phi = roll + t.angle_rad + 2 * M_PI * k / std::max(1, t.count);
            p.drawEllipse(c + fromTop(phi) * (t.axisDistance_m() * s), t.outerRadius_m * s, t.outerRadius_m * s);
        }
}

// Fins seen from aft about the body axis at c: fin k of a set at roll angle
// roll + rotation_rad + 2 pi k / n from the top. A fin is its thickness wide, plus the sideways
// run of its root chord when canted. A set in a stage the shown configuration switches off
// (switchedOff of its leading edge) is drawn pale and dashed, as in the side view; those are
// drawn first, so that a flying set at the same angles shows over them.
template <class SwitchedOff>
void drawAftFins(QPainter& p, QPointF c, double s, const std::vector<FinGeometry>& fins, double roll,
                 const SwitchedOff& switchedOff)
{
    std::vector<const FinGeometry*> order;
    for (const auto& fin : fins)
        if (switchedOff(fin.xRootLeadingEdge_m))
            order.push_back(&fin);
    for (const auto& fin : fins)
        if (!switchedOff(fin.xRootLeadingEdge_m))
            order.push_back(&fin);
    for (const FinGeometry* set : order) {
        const FinGeometry& fin = *set;
        const bool off = switchedOff(fin.xRootLeadingEdge_m);
        p.setPen(off ? QPen(QColor(150, 155, 165), 1.0, Qt::DashLine) : QPen(QColor(40, 50, 70), 1.4));
        p.setBrush(off ? QColor(232, 234, 238) : QColor(150, 170, 190));
        const int n = std::max(1, fin.count);
        double chord = 0;
        for (const auto& pt : fin.planform.points)
            chord = std::max(chord, pt.first);
        const double width = fin.thickness_m + chord * std::abs(std::sin(fin.cant_rad));
        const double rotation = std::isfinite(fin.rotation_rad) ? fin.rotation_rad : 0.0;
        for (int k = 0; k < n; ++k) {
            const QPointF u = fromTop(roll + rotation + 2 * M_PI * k / n);  // radial, screen coordinates
            const QPointF t(-u.y(), u.x());
            const double r0 = fin.bodyRadius_m * s, r1 = (fin.bodyRadius_m + fin.planform.span_m) * s;
            const double w = std::max(1.5, width * s) / 2;
            QPolygonF poly;
            poly << c + u * r0 - t * w << c + u * r0 + t * w << c + u * r1 + t * w << c + u * r1 - t * w;
            p.drawPolygon(poly);
        }
    }
}

void drawDimensions(QPainter& p, const Frame& f, const RocketGeometry& g, double bottomY)
{
    const UnitSystem& u = UnitSystem::instance();
    p.setPen(QPen(QColor(90, 90, 90), 1.0));
    const QPointF a(f.at(0, 0).x(), bottomY), b(f.at(g.length_m, 0).x(), bottomY);
    p.drawLine(a, b);
    p.drawLine(a + QPointF(0, -4), a + QPointF(0, 4));
    p.drawLine(b + QPointF(0, -4), b + QPointF(0, 4));
    const QString text = QObject::tr("Length %1, max. diameter %2")
                             .arg(u.format(g.length_m, Quantity::Length), u.format(2 * g.referenceRadius_m, Quantity::Length));
    const QRectF textBox(a.x(), bottomY + 3, b.x() - a.x(), 18);
    p.drawText(textBox, Qt::AlignHCenter | Qt::AlignTop, text);
}

} // namespace

RocketProfileView::RocketProfileView(LiveAnalysis* analysis, QWidget* parent)
    : QWidget(parent), analysis_(analysis)
{
    setAutoFillBackground(true);
    setBackgroundRole(QPalette::Base);
    connect(analysis, &LiveAnalysis::updated, this, qOverload<>(&QWidget::update));
    connect(&UnitSystem::instance(), &UnitSystem::changed, this, qOverload<>(&QWidget::update));
}

void RocketProfileView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    render(p, rect());
}

void RocketProfileView::render(QPainter& p, const QRectF& area) const
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(area, QColor(252, 252, 253));
    const DesignAnalysis& a = analysis_->current();
    Layout lay;
    if (!layoutFor(a, area, &lay)) {
        p.setPen(QColor(110, 110, 110));
        p.drawText(area, Qt::AlignCenter | Qt::TextWordWrap,
                   a.error.isEmpty() ? tr("Add a nose cone and a body tube to the stage.") : a.error);
        p.restore();
        return;
    }
    const RocketGeometry& g = a.geometry;
    const Frame& f = lay.side;

    drawPods(p, f, g, Pass::Behind);
    drawTubeFins(p, f, g.tubeFins, Pass::Behind);
    drawFins(p, f, g.fins, Pass::Behind);
    drawBody(p, f, g.body);
    drawGuides(p, f, g);
    drawInternals(p, f, a);
    drawTubeFins(p, f, g.tubeFins, Pass::Front);
    drawFins(p, f, g.fins, Pass::Front);
    drawPods(p, f, g, Pass::Front);
    const auto asBuilt = [this](double x) { return asBuiltX_m(x); };
    // Far to near (passOf: body z > 0 is turned away from the viewer), so a cluster's near
    // motors cover the ones behind them.
    std::vector<const DesignAnalysis::ShownMotor*> motors;
    for (const DesignAnalysis::ShownMotor& m : a.motors)
        motors.push_back(&m);
    std::stable_sort(motors.begin(), motors.end(), [](const auto* l, const auto* r) { return l->depthZ_m > r->depthZ_m; });
    for (const DesignAnalysis::ShownMotor* m : motors)
        drawMotor(p, f, *m, asBuilt);
    drawSwitchedOffStages(p, lay, g);
    if (a.valid)
        drawMarkers(p, f, a, asBuilt);
    drawDimensions(p, f, g, f.origin.y() + lay.extent * f.scale + 12);
    drawAftView(p, lay, g);
    if (selected_) {
        p.setPen(QPen(QColor(255, 140, 0), 2.0));
        p.setBrush(QColor(255, 170, 0, 50));
        for (const QRectF& r : partRectsIn(*selected_, lay))
            if (!r.isEmpty())
                p.drawRect(r.adjusted(-2, -2, 2, 2));
    }

    // Header line: what a flyer checks first.
    const UnitSystem& u = UnitSystem::instance();
    p.setPen(QColor(40, 40, 40));
    QString head;
    if (a.valid)
        head = tr("Stability %1 cal (%2 %)   CG %3   CP %4   at Mach %5")
                   .arg(a.stability.margin_cal, 0, 'f', 2)
                   .arg(a.stability.margin_percent, 0, 'f', 1)
                   .arg(u.format(a.stability.cg_m, Quantity::Length), u.format(a.stability.cp_m, Quantity::Length))
                   .arg(a.mach, 0, 'f', 2);
    else
        head = a.error;
    if (const std::string config = analysis_->shownConfiguration(); !config.empty())
        head += tr("   (configuration \u201c%1\u201d)").arg(QString::fromStdString(config));
    p.drawText(QRectF(area.left() + 8, area.top() + 6, area.width() - 16, 20), Qt::AlignLeft, head);
    p.restore();
}

bool RocketProfileView::layoutFor(const DesignAnalysis& a, const QRectF& area, Layout* lay)
{
    if (!a.hasGeometry || a.geometry.length_m <= 0)
        return false;
    const RocketGeometry& g = a.geometry;
    // Room for the header line above and the dimension line below the drawing, and for the aft
    // view on the right.
    const double margin = 14, header = 26, footer = 40;
    const double extent = maxFinExtent(g);
    const double drawingHeight = area.height() - header - footer - 2 * margin;
    const double aft = std::max(40.0, std::min(drawingHeight, 0.22 * area.width()));
    const double sideWidth = area.width() - 2 * margin - aft - margin;
    const double sx = sideWidth / g.length_m;
    const double sy = drawingHeight / (2 * extent);
    Frame f{std::max(1e-6, std::min(sx, sy)), {}};
    const double drawnLength = g.length_m * f.scale;
    const double top = area.top() + header + margin, bottom = area.bottom() - footer - margin;
    f.origin = QPointF(area.left() + margin + (sideWidth - drawnLength) / 2, 0.5 * (top + bottom));
    lay->side = f;
    lay->extent = extent;
    lay->aftCentre = QPointF(area.right() - margin - aft / 2, 0.5 * (top + bottom));
    lay->aftScale = std::max(1e-6, 0.5 * aft / (extent * 1.15));
    return true;
}

std::vector<ComponentPath> RocketProfileView::switchedOffStages() const
{
    std::vector<ComponentPath> out;
    const Design& d = analysis_->document()->design();
    const MotorConfiguration* config = findConfiguration(d, analysis_->shownConfiguration());
    if (!config)
        return out;
    for (const auto& c : d.rocket->children())
        if (c->type() == ComponentType::Stage && !config->isStageActive(c->name()))
            out.push_back(pathOf(*c));
    return out;
}

std::vector<std::pair<double, double>> RocketProfileView::switchedOffRanges() const
{
    std::vector<std::pair<double, double>> out;
    for (const ComponentPath& path : switchedOffStages())
        if (const Component* stage = analysis_->document()->component(path))
            out.emplace_back(stage->absoluteX(), stage->absoluteX() + stage->length());
    return out;
}

bool RocketProfileView::inStageSwitchedOff(double x_m) const
{
    for (const auto& [x0, x1] : switchedOffRanges())
        if (x_m >= x0 && x_m < x1)
            return true;
    return false;
}

double RocketProfileView::shownRocketOffset_m() const
{
    return asBuiltX_m(0);
}

double RocketProfileView::asBuiltX_m(double shownX_m) const
{
    // configuredDesign removes the switched-off stages and the rest stack from the nose again,
    // each with its length: the first that flies begins at 0 in its rocket, the next where it
    // ends. A position moves with the flying stage whose range holds it (the first one's before
    // it, the last one's past it).
    const std::vector<ComponentPath> off = switchedOffStages();
    double shownStart = 0, offset = 0;
    bool first = true;
    for (const auto& c : analysis_->document()->rocket().children()) {
        if (c->type() != ComponentType::Stage || std::find(off.begin(), off.end(), pathOf(*c)) != off.end())
            continue;
        if (first || shownX_m >= shownStart)
            offset = c->absoluteX() - shownStart;
        first = false;
        shownStart += c->length();
    }
    return shownX_m + offset;
}

// A switched-off stage: everything drawn over its length washed towards the paper, and its body
// outlined dashed, with a note of why.
void RocketProfileView::drawSwitchedOffStages(QPainter& p, const Layout& lay, const RocketGeometry& g) const
{
    const Frame& f = lay.side;
    const double h = lay.extent * 1.05;
    p.save();
    for (const auto& [x0, x1] : switchedOffRanges()) {
        const QRectF band = QRectF(f.at(x0, h), f.at(x1, -h)).normalized();
        p.fillRect(band, QColor(252, 252, 253, 190));
        std::vector<BodySegment> body;
        for (const auto& seg : g.body)
            if (seg.x0_m >= x0 - 1e-9 && seg.x0_m < x1 - 1e-9)
                body.push_back(seg);
        p.setPen(QPen(QColor(120, 125, 135), 1.2, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        QPolygonF top, bottom;
        for (const auto& seg : body) {
            const int n = seg.isCylinder() ? 1 : 24;
            for (int i = 0; i <= n; ++i) {
                const double xl = seg.length_m * i / n;
                top << f.at(seg.x0_m + xl, seg.radiusAt(xl));
                bottom << f.at(seg.x0_m + xl, -seg.radiusAt(xl));
            }
        }
        for (int i = bottom.size() - 1; i >= 0; --i)
            top << bottom[i];
        if (!top.isEmpty())
            p.drawPolygon(top);
        p.setPen(QColor(110, 110, 110));
        p.drawText(QRectF(band.left(), band.top() - 2, band.width(), 14), Qt::AlignHCenter | Qt::AlignTop,
                   tr("not flown"));
    }
    p.restore();
}

std::vector<RocketProfileView::AftInstance> RocketProfileView::aftInstances(const Layout& lay) const
{
    std::vector<AftInstance> out;
    const RocketGeometry& g = analysis_->current().geometry;
    for (size_t k = 0; k < g.pods.size(); ++k) {
        const PodGeometry& pod = g.pods[k];
        double radius = 0;
        for (const auto& seg : pod.body)
            radius = std::max({radius, seg.foreRadius_m, seg.aftRadius_m});
        for (int i = 0; i < std::max(1, pod.instances); ++i) {
            const double phi = pod.instanceAngle_rad(i);
            out.push_back({static_cast<int>(k), i, phi,
                           lay.aftCentre + fromTop(phi) * (pod.radialDistance_m * lay.aftScale), radius * lay.aftScale});
        }
    }
    return out;
}

void RocketProfileView::drawAftView(QPainter& p, const Layout& lay, const RocketGeometry& g) const
{
    const QPointF c = lay.aftCentre;
    const double s = lay.aftScale;
    const auto off = [this](double x) { return inStageSwitchedOff(x); };
    p.save();
    p.setPen(QColor(110, 110, 110));
    p.drawText(QRectF(c.x() - 60, c.y() - lay.extent * s * 1.15 - 18, 120, 16), Qt::AlignCenter, tr("From aft"));
    // The body: its largest section, and the aft end's.
    drawAftBody(p, c, s, g.referenceRadius_m, g.aftRadius_m);
    drawAftTubeFins(p, c, s, g.tubeFins, 0.0);
    drawAftFins(p, c, s, g.fins, 0.0, off);
    // Each pod or booster instance at its radius and angle, with its own tube fins and fins
    // turned with it (as the aerodynamics counts them: AeroBuildUp, "a pod instance turns its
    // fins with it").
    for (const AftInstance& in : aftInstances(lay)) {
        const PodGeometry& pod = g.pods[static_cast<size_t>(in.pod)];
        const double aftR = pod.body.empty() ? 0 : pod.body.back().aftRadius_m;
        if (!pod.body.empty())
            drawAftBody(p, in.centre, s, in.radius_px / s, aftR, off(pod.body.front().x0_m));
        drawAftTubeFins(p, in.centre, s, pod.tubeFins, in.angle_rad);
        drawAftFins(p, in.centre, s, pod.fins, in.angle_rad, off);
    }
    // Rail guides on top, as drawn in the side view.
    p.setPen(QPen(QColor(40, 50, 70), 1.4));
    p.setBrush(QColor(160, 160, 160));
    const double h = std::max(0.004, 0.12 * g.referenceRadius_m) * s;
    for (const auto& pr : g.protuberances) {
        const double w = std::max(4.0, (pr.kind == Protuberance::Lug ? 0.6 : 0.3) * h);
        p.drawRect(QRectF(QPointF(c.x() - w / 2, c.y() - g.referenceRadius_m * s - h), QSizeF(w, h)));
    }
    p.restore();
}

std::vector<QRectF> RocketProfileView::partRectsIn(const ComponentPath& path, const Layout& lay) const
{
    const Component* comp = analysis_->document()->component(path);
    if (!comp || comp->type() == ComponentType::Rocket || comp->type() == ComponentType::Stage)
        return {};
    const Frame& f = lay.side;
    const double x = comp->absoluteX();
    const double len = comp->length();
    // A part of a pod or booster set is drawn beside the body once per instance, each on its
    // instance's axis (d cos phi, as drawPods draws it): one rectangle per distinct axis, the
    // highest first. For a set inside a set only the nearest set's offsets are taken.
    std::vector<double> axes{0.0};
    for (const Component* a = comp->parent(); a; a = a->parent())
        if (isInstanceSet(a->type())) {
            const auto& set = static_cast<const PodSet&>(*a);
            axes.clear();
            for (int i = 0; i < std::max(1, set.instanceCount()); ++i)
                axes.push_back(set.radialDistance_m() * std::cos(set.instanceAngle_rad(i)));
            std::sort(axes.begin(), axes.end(), std::greater<>());
            axes.erase(std::unique(axes.begin(), axes.end(), [](double l, double r) { return std::abs(l - r) < 1e-9; }),
                       axes.end());
            break;
        }
    auto box = [&](double x0, double x1, double r0, double r1) {
        std::vector<QRectF> out;
        for (const double axis : axes)
            out.push_back(QRectF(f.at(x0, axis + r1), f.at(x1, axis + r0)).normalized());
        return out;
    };
    if (comp->isBodyComponent()) {
        const double r = std::max(comp->outerRadiusAt(0), comp->outerRadiusAt(len));
        return box(x, x + len, -r, r);
    }
    if (const auto* fins = dynamic_cast<const FinSet*>(comp)) {
        double x0 = INFINITY, x1 = -INFINITY;
        for (const auto& pt : fins->planformPoints()) {
            x0 = std::min(x0, pt.first);
            x1 = std::max(x1, pt.first);
        }
        if (!std::isfinite(x0))
            return {};
        // The upper fin (in the view plane); the lower one mirrors it.
        return box(x + x0, x + x1, fins->bodyRadius(), fins->bodyRadius() + fins->planform().span_m);
    }
    if (comp->type() == ComponentType::TubeFinSet) {
        for (const auto& t : analysis_->current().geometry.tubeFins)
            if (std::abs(t.x_m - x) < 1e-12 && t.length_m == len)
                return box(x, x + len, t.bodyRadius_m, t.axisDistance_m() + t.outerRadius_m);
        return {};
    }
    if (comp->type() == ComponentType::LaunchLug || comp->type() == ComponentType::RailButton) {
        const double rb = comp->parent() ? comp->parent()->outerRadiusAt(std::max(0.0, x - comp->parent()->absoluteX())) : 0;
        const double h = std::max(0.004, 0.12 * analysis_->current().geometry.referenceRadius_m);
        return box(x, x + std::max(len, 0.006), rb, rb + h);
    }
    // Inner parts: as drawn (collectInternalParts), a cluster's tubes together.
    std::optional<std::pair<double, double>> across;
    double x0 = 0, x1 = 0;
    for (const InternalPart& part : analysis_->current().internals)
        if (part.component == comp) {
            const double lo = part.centreY_m - part.outerRadius_m, hi = part.centreY_m + part.outerRadius_m;
            across = across ? std::make_pair(std::min(across->first, lo), std::max(across->second, hi)) : std::make_pair(lo, hi);
            x0 = part.x0_m;
            x1 = part.x0_m + part.length_m;
        }
    return across ? box(x0, x1, across->first, across->second) : std::vector<QRectF>{};
}

std::optional<RocketProfileView::Layout> RocketProfileView::layout(const QRectF& area) const
{
    Layout lay;
    if (!layoutFor(analysis_->current(), area, &lay))
        return std::nullopt;
    return lay;
}

QRectF RocketProfileView::partRect(const ComponentPath& path) const
{
    const std::vector<QRectF> all = partRects(path);
    return all.empty() ? QRectF() : all.front();
}

std::vector<QRectF> RocketProfileView::partRects(const ComponentPath& path) const
{
    Layout lay;
    if (!layoutFor(analysis_->current(), QRectF(rect()), &lay))
        return {};
    return partRectsIn(path, lay);
}

std::optional<ComponentPath> RocketProfileView::partAt(const QPointF& pos) const
{
    Layout lay;
    if (!layoutFor(analysis_->current(), QRectF(rect()), &lay))
        return std::nullopt;
    std::optional<ComponentPath> best;
    double bestArea = INFINITY;
    analysis_->document()->rocket().visit([&](const Component& c) {
        const ComponentPath path = pathOf(c);
        // A part inside the body is hit only well inside its outline, so that a click on the
        // body's edge picks the tube (a packed parachute fills nearly all of its bay).
        const bool inside = !c.isBodyComponent() && !dynamic_cast<const FinSet*>(&c) && c.type() != ComponentType::TubeFinSet
                            && c.type() != ComponentType::LaunchLug && c.type() != ComponentType::RailButton;
        for (QRectF r : partRectsIn(path, lay)) {
            if (r.isEmpty())
                continue;
            if (inside)
                r.adjust(2, 2, -2, -2);
            // Fins and guides are drawn above and below the axis: test the mirror image too.
            const QRectF mirrored(QPointF(r.left(), 2 * lay.side.origin.y() - r.bottom()), QSizeF(r.width(), r.height()));
            const bool hit = r.contains(pos) || mirrored.contains(pos);
            const double area = r.width() * r.height();
            if (hit && area < bestArea) {
                bestArea = area;
                best = path;
            }
        }
    });
    return best;
}

void RocketProfileView::setSelectedPath(const std::optional<ComponentPath>& path)
{
    if (path == selected_)
        return;
    selected_ = path;
    update();
}

void RocketProfileView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::LeftButton)
        if (const auto path = partAt(e->position()))
            emit componentClicked(*path);
    QWidget::mousePressEvent(e);
}

} // namespace loft::ui
