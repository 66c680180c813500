#pragma once
// Side profile of the rocket, to scale, from the core geometry (Assembly.h), seen from roll angle
// 270 degrees (the nose on the left): the body of revolution, the fins projected into the view
// plane (a fin at roll angle phi shows its span times |cos phi|; one seen edge-on its thickness,
// over the body when it points at the viewer), each pod or booster instance with its axis d cos phi
// above the rocket's (d its radial distance, phi its roll angle) and its own fins and tube fins,
// behind the body or, on the near side (sin phi < 0), over it, rail guides, inner parts dashed,
// every stage's motor in its mount (LiveAnalysis: DesignAnalysis::motors), the CG and CP
// markers, and the length and largest diameter; beside it, the view from aft: the body, each fin at its roll
// angle (its cant shows as the chord's sideways extent), the rail guides on top, and each pod or
// booster instance at its radius and angle with its own fins (turned with it).
// The numbers and marks are those of the configuration the stability panel shows
// (LiveAnalysis::shownConfiguration): the stages it switches off are drawn washed out with a
// dashed outline (as OpenRocket greys inactive stages), and the CG, CP and motor of the rocket it
// flies are drawn where that rocket sits in the rocket as built.
// A click on a part names it (componentClicked; the Design page selects it); the selected part is
// outlined. Repaints whenever the LiveAnalysis updates.
#include "editor/LiveAnalysis.h"

#include <QWidget>

#include <optional>
#include <utility>
#include <vector>

namespace loft::ui {

class RocketProfileView : public QWidget {
    Q_OBJECT
public:
    // Drawing frame of the side view, and where the aft view goes.
    struct Frame {
        double scale;    // px per m
        QPointF origin;  // nose tip on the axis
        QPointF at(double x, double r) const { return {origin.x() + x * scale, origin.y() - r * scale}; }
    };
    struct Layout {
        Frame side;
        double extent = 0;  // largest radius with the fins, m
        QPointF aftCentre;
        double aftScale = 1;
    };

    explicit RocketProfileView(LiveAnalysis* analysis, QWidget* parent = nullptr);
    QSize sizeHint() const override { return {800, 260}; }
    QSize minimumSizeHint() const override { return {320, 140}; }
    // Draws the view into any paint device (used by paintEvent, export and tests).
    void render(QPainter& p, const QRectF& area) const;
    // The part drawn at a point of the widget (the smallest one there: a fin before its tube);
    // empty if none.
    std::optional<ComponentPath> partAt(const QPointF& pos) const;
    // The part to outline (empty: none).
    void setSelectedPath(const std::optional<ComponentPath>& path);
    std::optional<ComponentPath> selectedPath() const { return selected_; }
    // Where render() draws into `area`; empty when there is nothing to draw.
    std::optional<Layout> layout(const QRectF& area) const;
    // Where a part is drawn in the side view (widget coordinates; empty if not drawn): one
    // rectangle, or for a part of a pod or booster set one per instance on its own axis across
    // the view, the highest first (partRect: that one).
    std::vector<QRectF> partRects(const ComponentPath& path) const;
    QRectF partRect(const ComponentPath& path) const;
    // The rocket's stages the shown configuration switches off (drawn washed out), fore to aft.
    std::vector<ComponentPath> switchedOffStages() const;
    // Where the shown configuration's rocket begins in the rocket as built: the as-built x of
    // the fore end of its fore-most stage (0 unless the nose's stage is switched off).
    double shownRocketOffset_m() const;
    // Where a position of the shown configuration's rocket (from its own nose) lies in the
    // rocket as built: shifted with the flying stage whose length holds it, past every stage
    // switched off fore of it. Its CG, CP and motors are drawn there.
    double asBuiltX_m(double shownX_m) const;
    // One pod or booster instance in the view from aft: the set (index into
    // RocketGeometry::pods), the instance, its roll angle from the top, its axis and largest
    // radius in widget coordinates of `lay`. What drawAftView draws, in this order.
    struct AftInstance {
        int pod = 0, instance = 0;
        double angle_rad = 0;
        QPointF centre;
        double radius_px = 0;
    };
    std::vector<AftInstance> aftInstances(const Layout& lay) const;

signals:
    void componentClicked(const loft::ui::ComponentPath& path);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* e) override;

private:
    static bool layoutFor(const DesignAnalysis& a, const QRectF& area, Layout* lay);
    std::vector<QRectF> partRectsIn(const ComponentPath& path, const Layout& lay) const;
    void drawAftView(QPainter& p, const Layout& lay, const RocketGeometry& g) const;
    void drawSwitchedOffStages(QPainter& p, const Layout& lay, const RocketGeometry& g) const;
    // True when the as-built position x lies in a stage the shown configuration switches off.
    bool inStageSwitchedOff(double x_m) const;
    // The [fore, aft] x of each switched-off stage.
    std::vector<std::pair<double, double>> switchedOffRanges() const;

    LiveAnalysis* analysis_;
    std::optional<ComponentPath> selected_;
};

} // namespace loft::ui
