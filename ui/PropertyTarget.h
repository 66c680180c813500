#pragma once
// Which PropertySet of a Design an edit addresses: a component's (by path) or one of the
// design-level sets (launch conditions, simulation options, Monte Carlo dispersions).
#include "ComponentPath.h"
#include "model/Design.h"

namespace loft::ui {

// Change flags of the design-level parts, above core's ChangeFlag bits (Component.h).
enum DocumentChange : unsigned {
    ChangeConditions = 1u << 8,
    ChangeOptions = 1u << 9,
    ChangeDispersion = 1u << 10,
    ChangeMotor = 1u << 11,
    ChangeDocument = 1u << 12,  // a new, opened or reloaded design: everything changed
    ChangeSigma = 1u << 13,     // a standard deviation only (no effect on a nominal flight)
    ChangeSimulations = 1u << 14,  // the simulations list (names, entries, the active one)
    ChangeSimulationResults = 1u << 15,  // Loft's last results of a simulation (no flight input)
    ChangeConfigurations = 1u << 16,  // the named motor configurations (ConfigurationState.h)
    ChangeEverything = 0xffffffffu,
};

struct PropertyTarget {
    enum Kind { ComponentProps, Conditions, Options, Dispersion };
    Kind kind = ComponentProps;
    ComponentPath path;  // for ComponentProps

    static PropertyTarget component(const ComponentPath& p) { return {ComponentProps, p}; }
    static PropertyTarget conditions() { return {Conditions, {}}; }
    static PropertyTarget options() { return {Options, {}}; }
    static PropertyTarget dispersion() { return {Dispersion, {}}; }

    // The addressed set, or nullptr when the component path does not exist.
    const PropertySet* resolve(const Design& d) const;
    // Flags a change of this set raises (component edits raise core's geometry/mass/aero bits).
    unsigned changeFlags() const;
    bool operator==(const PropertyTarget& o) const { return kind == o.kind && path == o.path; }
    bool operator!=(const PropertyTarget& o) const { return !(*this == o); }
};

} // namespace loft::ui
