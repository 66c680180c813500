#include "files/DesignPaths.h"

#include "model/PodSet.h"
#include "motor/ResolveMotor.h"
#include "util/RelativePath.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace loft {

namespace {

// The folder of a design file, absolute and normal (a bare file name: the current folder).
fs::path anchorFolder(const std::string& designPath)
{
    return fs::absolute(fs::path(designPath).parent_path()).lexically_normal();
}

class Rebase {
public:
    Rebase(const std::string& from, const std::string& to)
        : from_(from), fromDir_(anchorFolder(from)), toDir_(anchorFolder(to))
    {
    }
    bool moves() const { return fromDir_ != toDir_; }

    void path(std::string& p) const
    {
        if (p.empty() || fs::path(p).is_absolute())
            return;
        const fs::path target = (fromDir_ / p).lexically_normal();
        const fs::path rel = target.lexically_relative(toDir_);
        p = rel.empty() ? target.string() : rel.generic_string();
    }

    void motor(std::string& ref, MotorSettings& s) const
    {
        if (const auto named = motorFileOf(ref, from_)) {
            std::string file = named->file;
            path(file);
            ref = named->designation.empty() ? file : file + "#" + named->designation;
        }
        path(s.propellantMassCurve);
    }

    void conditions(LaunchConditions& c) const
    {
        path(c.atmosphereTable);
        path(c.weatherFile);
    }

    void options(SimulationOptions& o) const
    {
        path(o.dragTablePowerOff);
        path(o.dragTablePowerOn);
    }

private:
    std::string from_;
    fs::path fromDir_, toDir_;
};

void rebaseConfigurationMotors(const Rebase& r, std::map<std::string, MountMotor>& entries)
{
    for (auto& [name, m] : entries)
        r.motor(m.motorRef, m.motorSettings);
}

// The motors of pod and booster sets, wherever they sit in the tree, and every mount's motors
// of the named configurations (model/MotorConfiguration.h).
void rebaseTreeMotors(const Rebase& r, Component& c)
{
    if (auto* set = dynamic_cast<PodSet*>(&c)) {
        r.motor(set->motorRef, set->motorSettings);
        rebaseConfigurationMotors(r, set->configurationMotors);
    }
    if (auto* stage = dynamic_cast<Stage*>(&c))
        rebaseConfigurationMotors(r, stage->configurationMotors);
    for (const auto& child : c.children())
        rebaseTreeMotors(r, *child);
}

} // namespace

void rebaseDesignPaths(Design& d, const std::string& newPath)
{
    if (d.sourcePath.empty()) {
        d.sourcePath = newPath;
        return;
    }
    const Rebase r(d.sourcePath, newPath);
    if (!r.moves()) {
        d.sourcePath = newPath;
        return;
    }
    r.motor(d.motorRef, d.motorSettings);
    r.conditions(d.conditions);
    r.options(d.options);
    if (d.rocket) {
        for (const auto& child : d.rocket->children())
            if (auto* st = dynamic_cast<Stage*>(child.get()))
                r.motor(st->motorRef, st->motorSettings);
        rebaseTreeMotors(r, *d.rocket);
    }
    for (SimulationCase& c : d.simulations) {
        r.motor(c.motorRef, c.motorSettings);
        r.conditions(c.conditions);
        r.options(c.options);
    }
    d.sourcePath = newPath;
}

} // namespace loft
