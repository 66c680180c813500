#pragma once
// Geometry, mass and static stability of the document's design, recomputed synchronously on
// every edit that can change them, so that the profile view and the stability panel show the
// edited rocket in the same frame (issue: "update on every edit, within one frame").
// lastComputeMs() reports how long the last recomputation took.
//
// Stability is computed with the motors loaded (at ignition), as the CLI's `stability` command
// does: each motor's mass at t = 0 placed with its aft end at its mount's aft end + overhang; a
// staged rocket's upper stages carry their own motors, and each stack above a separation is
// computed too (stacks).
//
// The simulation shown (setConfiguration; the name is older than the named configurations): the
// numbers are those of one simulation of the design's list with its own motor in the aft-most
// stage that flies. Choosing one changes nothing in the design; -1 (the default) follows the
// active simulation.
//
// The named motor configuration (setNamedConfiguration, model/MotorConfiguration.h): the numbers
// are those of configuredDesign of it (its switched-off stages removed, its mounts' motors in
// place; the simulation's motor in the aft-most stage that flies), by default the configuration
// the shown simulation flies. The geometry (the profile) stays the edited rocket's.
#include "DesignDocument.h"
#include "ReadOnce.h"
#include "aero/Stability.h"
#include "model/Assembly.h"
#include "sim/StackStability.h"

#include <QObject>
#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace loft::ui {

// A part drawn inside the body (dashed) in the profile view.
struct InternalPart {
    const Component* component;  // valid until the next edit of the design
    ComponentType type;
    double x0_m, length_m;
    double outerRadius_m, innerRadius_m;  // inner 0 for solid parts
    // Its centre across the axis in the side view (body y, model/ClusterPattern.h): 0 but for a
    // cluster's tubes, one entry each.
    double centreY_m = 0;
};

struct DesignAnalysis {
    bool valid = false;        // stability computed; false: error says why
    bool hasGeometry = false;  // the body could be built (the profile can be drawn)
    QString error;
    RocketGeometry geometry;
    StabilityReport stability;  // the full stack's, every stage's motor loaded
    // The full stack and each stack above a separation (sim/StackStability.h); one entry for a
    // one-stage rocket.
    std::vector<StackStability> stacks;
    std::vector<InternalPart> internals;
    bool hasMotor = false;     // the aft-most stage's (the simulation's) motor is loaded
    QString motorName;         // its designation
    MassProperties motorMass;  // at ignition, about the nose tip
    // Every stage's motor as the profile draws it, each in its stage's mount (motorForeX, as the
    // flight places it), positions in the shown configuration's rocket: the upper stages' own
    // (StackStability's), fore to aft, then the aft-most stage's, then the inner tubes' own
    // and the pod and booster sets' motors in tree order; a cluster's motor once in each of its
    // tubes, a set's once in each instance's mount (setMotorMount) (centreY_m, as InternalPart's;
    // depthZ_m its body z, > 0 farther from the viewer, so the profile draws the far ones
    // first).
    struct ShownMotor {
        QString name;
        double foreX_m = 0, length_m = 0, radius_m = 0;
        double centreY_m = 0, depthZ_m = 0;
    };
    std::vector<ShownMotor> motors;
    double mach = 0.3;
};

class LiveAnalysis : public QObject {
    Q_OBJECT
public:
    explicit LiveAnalysis(DesignDocument* doc, QObject* parent = nullptr);

    const DesignAnalysis& current() const { return analysis_; }
    DesignDocument* document() const { return doc_; }
    double mach() const { return analysis_.mach; }
    void setMach(double mach);
    double lastComputeMs() const { return lastMs_; }
    void recompute();
    // The simulation whose motor configuration is shown (-1: the active one). An index beyond
    // the list (after a simulation is deleted) falls back to the active one.
    void setConfiguration(int simulation);
    int configuration() const { return configuration_; }
    // The named configuration shown: a name, "" for the design as built, nullopt (the default,
    // and after setConfiguration) for the one the shown simulation flies. A name the design no
    // longer has falls back to the simulation's.
    void setNamedConfiguration(std::optional<std::string> name);
    const std::optional<std::string>& namedConfiguration() const { return named_; }
    // The configuration the numbers are for ("" : as built).
    std::string shownConfiguration() const;

signals:
    void updated();

private:
    DesignDocument* doc_;
    // The aft-most mount's motor of the shown configuration (nullptr: none); `error` says why a
    // named motor could not be read.
    const Motor* configurationMotor(QString* error);
    // Forgets the stage and tube motors read for the shown configuration.
    void resetConfigurationMotors();

    DesignAnalysis analysis_;
    double lastMs_ = 0;
    int configuration_ = -1;
    // The chosen configuration's motor, read once (reset by every motor or list edit).
    ReadOnce<std::optional<Motor>> configMotor_;
    std::optional<std::string> named_;
    // The upper stages' motors of the shown named configuration and the inner tubes' own motors
    // (sim/ResolvedDesign.h resolveTubeMotors), read once (reset as above and by every
    // configuration edit).
    ReadOnce<std::vector<std::optional<Motor>>> configStageMotors_;
    ReadOnce<std::vector<DesignReferences::SetMotor>> tubeMotors_;
    ReadOnce<std::vector<DesignReferences::SetMotor>> setMotors_;  // the pod and booster sets'

};

// The drawable inner parts of a rocket (absolute positions).
std::vector<InternalPart> collectInternalParts(const Rocket& rocket);

} // namespace loft::ui
