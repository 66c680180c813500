#include "sim/ResolvedDesign.h"

#include "model/MotorConfigurations.h"

#include "model/PodSet.h"
#include "motor/ResolveMotor.h"
#include "sim/MotorSetup.h"
#include "util/Angles.h"

namespace loft {

namespace {

// One mount's motor, as the design and each upper stage hold it: the exact curve if set, else the
// reference (none if empty), with that mount's numbers applied; errors name the design file.
std::optional<Motor> resolveMountMotor(const std::shared_ptr<const Motor>& curve, const std::string& ref,
                                       const MotorSettings& settings, const Design& design)
{
    try {
        if (curve)
            return applyMotorSettings(*curve, settings, design);
        if (ref.empty())
            return std::nullopt;
        return applyMotorSettings(resolveMotorReference(ref, design.sourcePath), settings, design);
    } catch (const InputError& e) {
        throw e.inFile(design.sourcePath);
    }
}

} // namespace

std::optional<Motor> resolveDesignMotor(const Design& design)
{
    return resolveMountMotor(design.motor, design.motorRef, design.motorSettings, design);
}

std::vector<std::optional<Motor>> resolveStageMotors(const Design& design)
{
    std::vector<std::optional<Motor>> out;
    const auto& stages = design.rocket->children();
    for (size_t i = 0; i + 1 < stages.size(); ++i) {
        const auto* st = dynamic_cast<const Stage*>(stages[i].get());
        out.push_back(st ? resolveMountMotor(st->motor, st->motorRef, st->motorSettings, design) : std::nullopt);
    }
    return out;
}

std::vector<int> indexPathOf(const Component& c)
{
    std::vector<int> path;
    for (const Component* p = &c; p->parent(); p = p->parent())
        path.insert(path.begin(), p->indexInParent());
    return path;
}

std::vector<DesignReferences::SetMotor> resolveSetMotors(const Design& design)
{
    std::vector<DesignReferences::SetMotor> out;
    design.rocket->visit([&](const Component& c) {
        if (!isInstanceSet(c.type()))
            return;
        const auto& set = static_cast<const PodSet&>(c);
        if (std::optional<Motor> m = resolveMountMotor(set.motor, set.motorRef, set.motorSettings, design))
            out.push_back({indexPathOf(c), std::move(*m)});
    });
    return out;
}

std::vector<DesignReferences::SetMotor> resolveTubeMotors(const Design& design)
{
    std::vector<DesignReferences::SetMotor> out;
    design.rocket->visit([&](const Component& c) {
        if (c.type() != ComponentType::InnerTube)
            return;
        const MountMotor& own = static_cast<const InnerTube&>(c).motor;
        if (std::optional<Motor> m = resolveMountMotor(own.motor, own.motorRef, own.motorSettings, design))
            out.push_back({indexPathOf(c), std::move(*m)});
    });
    return out;
}

namespace {
const Motor* motorAt(const std::vector<DesignReferences::SetMotor>& motors, const std::vector<int>& path)
{
    for (const DesignReferences::SetMotor& s : motors)
        if (s.path == path)
            return &s.motor;
    return nullptr;
}
} // namespace

const Motor* DesignReferences::setMotor(const std::vector<int>& path) const
{
    return motorAt(setMotors, path);
}

const Motor* DesignReferences::tubeMotor(const std::vector<int>& path) const
{
    return motorAt(tubeMotors, path);
}

namespace {

// The design's weather file at its site, launch time and window; errors as the header says.
WeatherSeries readDesignWeather(const Design& design, Warnings* warnings)
{
    const LaunchConditions& c = design.conditions;
    const std::string path = design.resolvePath(c.weatherFile);
    try {
        return WeatherSeries::read(path, radToDeg(c.get(LaunchConditions::Latitude)),
                                   radToDeg(c.get(LaunchConditions::Longitude)), c.launchTime_s,
                                   c.hasLaunchWindow() ? c.launchWindowStart_s : NAN,
                                   c.hasLaunchWindow() ? c.launchWindowEnd_s : NAN, warnings);
    } catch (const InputError& e) {
        // The weather file's own field, said as the design's field it comes from.
        const std::string& inner = e.where().field;
        std::string field = "weather_file";
        if (inner == "time")
            field = "launch_time_utc";
        else if (inner == "time window")
            field = "launch_time_window";
        else if (inner == "latitude" || inner == "longitude")
            field = inner;
        throw InputError({design.sourcePath, 0, field}, e.what());
    }
}

DesignReferences readReferences(const Design& design, const Motor* motor, Warnings* warnings)
{
    DesignReferences r;
    r.motor = motor ? std::optional<Motor>(*motor) : resolveDesignMotor(design);
    r.stageMotors = resolveStageMotors(design);
    r.setMotors = resolveSetMotors(design);
    r.tubeMotors = resolveTubeMotors(design);

    if (!design.conditions.atmosphereTable.empty())
        r.atmosphereTable = Atmosphere::fromTable(design.resolvePath(design.conditions.atmosphereTable), warnings);
    if (!design.conditions.weatherFile.empty())
        r.weather = readDesignWeather(design, warnings);
    const SimulationOptions& o = design.options;
    if (o.get(SimulationOptions::DragModel) == SimulationOptions::DragTable) {
        if (o.dragTablePowerOff.empty())
            throw InputError({design.sourcePath, 0, "drag table"},
                             "drag model 'table' needs a power-off C_D(Mach) file");
        r.dragPowerOff = DragTable::fromCsv(design.resolvePath(o.dragTablePowerOff), warnings);
        if (!o.dragTablePowerOn.empty())
            r.dragPowerOn = DragTable::fromCsv(design.resolvePath(o.dragTablePowerOn), warnings);
    }
    return r;
}

} // namespace

ResolvedDesign resolveDesign(const Design& design, const Motor* motor, Warnings* warnings)
{
    try {
        // The rocket that flies: the design's motor configuration applied (its stages switched
        // off removed, its mounts' motors in place), so that every reference read is its own.
        Design flown = configuredDesign(design);
        auto refs = std::make_shared<const DesignReferences>(readReferences(flown, motor, warnings));
        return {std::move(flown), std::move(refs)};
    } catch (const InputError& e) {
        throw e.inFile(design.sourcePath);
    }
}

} // namespace loft
