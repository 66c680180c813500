#include "sim/StagingPlan.h"

#include "model/Rocket.h"

namespace loft {

std::vector<StageTimes> planStaging(const std::vector<StageRules>& stages)
{
    const int n = static_cast<int>(stages.size());
    std::vector<StageTimes> t(stages.size());
    const double never = StageTimes::never;
    // From the aft-most stage up: a stage's ignition waits on the stage below, whose own
    // separation may in turn wait on that ignition (upper_ignition), which is settled right after.
    for (int j = n - 1; j >= 0; --j) {
        const StageRules& r = stages[static_cast<size_t>(j)];
        StageTimes& s = t[static_cast<size_t>(j)];
        const bool bottom = j == n - 1;
        // The event of the stage below, if it happens while the two are joined.
        const auto below = [&](double StageTimes::*what) {
            if (bottom)
                return never;
            const StageTimes& b = t[static_cast<size_t>(j + 1)];
            const bool waitsForUs = stages[static_cast<size_t>(j + 1)].separation
                                    == static_cast<int>(SeparationEvent::UpperIgnition);
            const double at = b.*what;
            return waitsForUs || at <= b.separation_s ? at : never;
        };
        double event = never;
        switch (static_cast<IgnitionEvent>(r.ignition)) {
        case IgnitionEvent::Automatic: event = bottom ? 0.0 : below(&StageTimes::ejection_s); break;
        case IgnitionEvent::Launch: event = 0.0; break;
        case IgnitionEvent::LowerBurnout: event = below(&StageTimes::burnout_s); break;
        case IgnitionEvent::LowerEjection: event = below(&StageTimes::ejection_s); break;
        case IgnitionEvent::Never: event = never; break;
        }
        if (r.hasMotor && event < never) {
            s.ignition_s = event + r.ignitionDelay_s;
            s.burnout_s = s.ignition_s + r.burnTime_s;
            if (r.hasEjection)
                s.ejection_s = s.burnout_s + r.ejectionDelay_s;
        }
        if (!bottom && stages[static_cast<size_t>(j + 1)].separation
                           == static_cast<int>(SeparationEvent::UpperIgnition)) {
            StageTimes& b = t[static_cast<size_t>(j + 1)];
            b.separation_s = s.ignition_s + stages[static_cast<size_t>(j + 1)].separationDelay_s;
        }
        if (j == 0)
            continue;
        double sep = never;
        switch (static_cast<SeparationEvent>(r.separation)) {
        case SeparationEvent::Ejection: sep = s.ejection_s; break;
        case SeparationEvent::Burnout: sep = s.burnout_s; break;
        case SeparationEvent::UpperIgnition: continue;  // set with the stage above
        case SeparationEvent::Launch: sep = 0.0; break;
        case SeparationEvent::Never: sep = never; break;
        }
        s.separation_s = sep + r.separationDelay_s;
    }
    return t;
}

StageTimes mountTimes(const std::vector<StageRules>& stages, std::size_t j, const StageRules& mount)
{
    std::vector<StageRules> withMount = stages;
    StageRules& r = withMount.at(j);
    r.ignition = mount.ignition;
    r.ignitionDelay_s = mount.ignitionDelay_s;
    r.hasMotor = mount.hasMotor;
    r.burnTime_s = mount.burnTime_s;
    r.hasEjection = mount.hasEjection;
    r.ejectionDelay_s = mount.ejectionDelay_s;
    return planStaging(withMount)[j];
}

} // namespace loft
