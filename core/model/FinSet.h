#pragma once
// Fin sets: `count` identical fins spaced evenly around a body tube, described by a planform
// polygon in the fin's own plane: x along the root chord from the root leading edge (positive
// aft), y spanwise from the root (positive outward). The fin set's local x = 0 is the root
// leading edge; its length() is the root chord.
#include "model/Component.h"

#include <utility>

namespace loft {

enum class FinCrossSection { Square = 0, Rounded, Airfoil };

// Integrals of a fin planform (one fin), from strips along the span.
struct FinPlanform {
    std::vector<std::pair<double, double>> points;  // polygon, root LE first, clockwise from root LE to tip to root TE
    double span_m = 0;
    double rootChord_m = 0;
    double area_m2 = 0;
    double centroidX_m = 0;  // from the root leading edge
    double centroidY_m = 0;  // from the root
    // Chord and leading-edge position at span station y (0 <= y <= span).
    double chordAt(double y) const;
    double leadingEdgeAt(double y) const;
};
FinPlanform makePlanform(std::vector<std::pair<double, double>> points);
// The x positions, sorted, where the horizontal line at height y crosses the closed polygon
// `points` (into `xs`, which is cleared first; reusing it avoids allocating per strip).
void planformCrossings(const std::vector<std::pair<double, double>>& points, double y, std::vector<double>& xs);

class FinSet : public Component {
public:
    enum Property { FinCount = CommonCount, Thickness, CantAngle, CrossSectionP, LiftSlope, Rotation, FirstOwn };
    int count() const { return static_cast<int>(prop(FinCount)); }
    // The first fin's angle about the body axis (OpenRocket's <rotation>); the others follow at
    // 2 pi / count. It matters for the normal force of a set of 1 or 2 fins (FinAero.h).
    double rotation_rad() const { return prop(Rotation); }
    double thickness() const { return prop(Thickness); }
    double cant_rad() const { return prop(CantAngle); }
    double liftSlope_perRad() const { return prop(LiftSlope); }  // 0: flat plate
    // The section's lift-curve slope against Mach, (Mach, per rad) points: when not empty it
    // replaces lift_slope, interpolated linearly and held at its end values (FinAero.h). Throws
    // InputError unless the Mach numbers are >= 0 and increase and each slope is in (0, 20].
    void setLiftSlopeTable(std::vector<std::pair<double, double>> table);
    const std::vector<std::pair<double, double>>& liftSlopeTable() const { return liftSlopeTable_; }
    FinCrossSection crossSection() const
    {
        return static_cast<FinCrossSection>(static_cast<int>(prop(CrossSectionP)));
    }
    virtual std::vector<std::pair<double, double>> planformPoints() const = 0;
    FinPlanform planform() const { return makePlanform(planformPoints()); }
    double length() const override;  // root chord
    // Radius of the body tube the fins sit on (parent's radius at the fin root), m.
    double bodyRadius() const;
    MassProperties computedMass() const override;

protected:
    using Component::Component;
    void copyExtraFrom(const Component& o) override;

private:
    std::vector<std::pair<double, double>> liftSlopeTable_;
};

// Specs: count, thickness, cant, cross_section, lift_slope, rotation; then `own`.
std::vector<PropertySpec> finSpecs(std::vector<PropertySpec> own);

class TrapezoidalFinSet : public FinSet {
public:
    enum Property { RootChord = FirstOwn, TipChord, Span, Sweep };
    TrapezoidalFinSet();
    std::vector<std::pair<double, double>> planformPoints() const override;

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<TrapezoidalFinSet>(); }
};

class EllipticalFinSet : public FinSet {
public:
    enum Property { RootChord = FirstOwn, Span };
    EllipticalFinSet();
    std::vector<std::pair<double, double>> planformPoints() const override;  // 64-gon half ellipse

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<EllipticalFinSet>(); }
};

class FreeformFinSet : public FinSet {
public:
    FreeformFinSet();
    std::vector<std::pair<double, double>> planformPoints() const override { return points_; }
    // Points from root LE (0,0) over the tip to the root TE (c,0). Throws InputError if there are
    // fewer than 3, they are not finite, any has y < 0, or the ends are not on the root (y = 0).
    void setPoints(std::vector<std::pair<double, double>> pts);

protected:
    std::unique_ptr<Component> cloneSelf() const override { return std::make_unique<FreeformFinSet>(); }
    void copyExtraFrom(const Component& o) override;

private:
    std::vector<std::pair<double, double>> points_;
};

} // namespace loft
