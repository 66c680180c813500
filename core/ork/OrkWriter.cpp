#include "ork/OrkWriter.h"

#include "util/Angles.h"
#include "model/Assembly.h"
#include "model/BodyTube.h"
#include "model/FinSet.h"
#include "model/InnerParts.h"
#include "model/MassComponent.h"
#include "model/MotorConfigurations.h"
#include "model/NoseCone.h"
#include "model/PodSet.h"
#include "model/Protuberances.h"
#include "model/RecoveryDevice.h"
#include "model/Simulations.h"
#include "model/Transition.h"
#include "motor/ResolveMotor.h"
#include "ork/OrkConfigurationPlan.h"
#include "util/AtomicFile.h"
#include "util/UtcTime.h"

#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

namespace loft {

namespace {

// OpenRocket's names of SeparationEvent's values, in its order (model/StagingEvents.h).
const char* const kSeparationEvents[] = {"ejection", "burnout", "upperignition", "launch", "never"};

// The shortest text that reads back as exactly `v` (std::to_chars: locale-independent, so an
// export read again flies the same numbers; OpenRocket's own files hold such texts, e.g.
// "5.000000000000004E-4").
std::string num(double v)
{
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, std::isfinite(v) ? v : 0.0);
    return std::string(buf, r.ptr);
}

pugi::xml_node text(pugi::xml_node parent, const char* name, const std::string& value)
{
    pugi::xml_node e = parent.append_child(name);
    e.text().set(value.c_str());
    return e;
}

pugi::xml_node number(pugi::xml_node parent, const char* name, double value)
{
    return text(parent, name, num(value));
}

// How many copies of `c` OpenRocket makes from the clustered inner tubes around it: the product
// of the cluster counts of c's inner-tube ancestors (not c's own). OpenRocket's MassCalculation
// (calculateStructure) computes a clustered tube's children once per tube, so an override on a
// part inside a cluster is one copy's mass; Loft's model does not multiply them (InnerParts.h).
int clusterCopiesAround(const Component& c)
{
    int n = 1;
    for (const Component* p = c.parent(); p; p = p->parent())
        if (p->type() == ComponentType::InnerTube)
            n *= std::max(1, static_cast<int>(p->prop(InnerTube::ClusterCount)));
    return n;
}

// The <overridemass> that makes OpenRocket weigh the part as Loft does, or nothing. A part no
// cluster touches: its own override, if any, as it is. In a cluster, Loft's mass of a part (its
// override, else its computed mass) is all of what it stands for: an import makes a clustered
// tube one tube of N times the mass, and the parts inside it likewise (OrkComponentReaders.cpp,
// OrkTreePasses.cpp applyMassOverrides). OpenRocket's meaning (RingComponent.getComponentMass,
// MassCalculation): a clustered tube's own mass, and an override on it, is for the set of N
// tubes; a part inside weighs, and its override counts, once per tube. So the tube's override is
// Loft's mass as it is, and a part inside N tubes gets Loft's mass / N. A tube clustered in Loft
// with no override gets its computed mass as the set's, so OpenRocket does not multiply it; an
// override of a part and its subcomponents is divided the same way (OpenRocket covers one
// copy's subtree).
std::optional<double> orkMassOverride(const Component& c)
{
    const int around = clusterCopiesAround(c);
    const bool clusteredTube = c.type() == ComponentType::InnerTube && c.prop(InnerTube::ClusterCount) > 1;
    if (c.prop(Component::OverrideMass) != 0.0)
        return c.prop(Component::MassOverride) / around;
    if (around == 1 && !clusteredTube)
        return std::nullopt;
    const double computed = c.computedMass().mass_kg;
    if (!(computed > 0))
        return std::nullopt;
    return computed / around;
}

const char* methodName(int m)
{
    static const char* const names[] = {"after", "top", "middle", "bottom", "absolute"};
    return names[std::clamp(m, 0, 4)];
}

class Writer {
public:
    Writer(const Design& d, Warnings* w, const Motor* motor) : design_(d), warnings_(w), activeMotor_(motor) {}
    std::string run();

private:
    // One OpenRocket motor configuration and simulation per Loft simulation: its settings (the
    // design as that simulation flies it, model/Simulations.h) and its motor, if it resolved.
    struct Config {
        std::string name;
        Design settings;
        std::optional<Motor> motor;
    };
    const Design& design_;
    Warnings* warnings_;
    const Motor* activeMotor_;
    std::vector<Config> configs_;
    OrkConfigurationPlan plan_;  // OpenRocket's configurations and each mount's motors in them

    void warn(const std::string& field, const std::string& message) const
    {
        if (warnings_)
            warnings_->push_back({{design_.sourcePath, 0, field}, message});
    }
    void common(pugi::xml_node e, const Component& c, bool positioned);
    // <element type="type" density="...">name</element> of density property `index`.
    void material(pugi::xml_node e, const Component& c, const char* element, int index, const char* type);
    void component(pugi::xml_node parent, const Component& c);
    void motorMount(pugi::xml_node e, const std::vector<OrkPlannedMotor>& motors, const Component& tube);
    void simulation(pugi::xml_node sims, const Config& config, const OrkPlannedConfiguration& orConfig);
    // A part's rule in each configuration the plan writes where it is not the part's own:
    // <element configid="..."> written by write(element, rule(configuration)).
    template <class Rule, class Write>
    void configurationRules(pugi::xml_node e, const char* element, Rule rule, Write write) const
    {
        const auto own = rule(std::string());
        for (const OrkPlannedConfiguration& pc : plan_.configurations) {
            const auto r = rule(pc.configuration);
            if (r == own)
                continue;
            pugi::xml_node x = e.append_child(element);
            x.append_attribute("configid") = pc.id.c_str();
            write(x, r);
        }
    }
    void separationRules(pugi::xml_node e, const Component& stageOrSet) const;
    void collectConfigs();
};

// Each configuration's separation rule of a stage or booster set where it is not its own
// (<separationconfiguration>, as OpenRocket writes it: event and delay).
void Writer::separationRules(pugi::xml_node e, const Component& c) const
{
    auto rule = [&](const std::string& name) {
        return c.type() == ComponentType::Stage ? separationRule(static_cast<const Stage&>(c), name)
                                                : separationRule(static_cast<const BoosterSet&>(c), name);
    };
    configurationRules(e, "separationconfiguration", rule, [](pugi::xml_node x, const SeparationRule& r) {
        text(x, "separationevent", kSeparationEvents[std::clamp(static_cast<int>(r.event), 0, 4)]);
        number(x, "separationdelay", r.delay_s);
    });
}

void Writer::common(pugi::xml_node e, const Component& c, bool positioned)
{
    text(e, "name", c.name());
    if (positioned) {
        const char* m = methodName(static_cast<int>(c.prop(Component::AxialMethodP)));
        pugi::xml_node a = number(e, "axialoffset", c.prop(Component::AxialOffset));
        a.append_attribute("method") = m;
        pugi::xml_node p = number(e, "position", c.prop(Component::AxialOffset));
        p.append_attribute("type") = m;
    }
    auto flag = [&](int i) { return c.prop(i) != 0.0 ? "true" : "false"; };
    if (const std::optional<double> mass = orkMassOverride(c)) {
        number(e, "overridemass", *mass);
        // A cluster's part without an override of its own: its mass only.
        const bool own = c.prop(Component::OverrideMass) != 0.0;
        text(e, "overridesubcomponentsmass", own ? flag(Component::OverrideSubcomponentsMass) : "false");
    }
    if (c.prop(Component::OverrideCg) != 0.0) {
        number(e, "overridecg", c.prop(Component::CgOverride));
        text(e, "overridesubcomponentscg", flag(Component::OverrideSubcomponentsCg));
    }
    if (c.prop(Component::OverrideCd) != 0.0) {
        number(e, "overridecd", c.prop(Component::CdOverride));
        text(e, "overridesubcomponentscd", flag(Component::OverrideSubcomponentsCd));
    }
}

void Writer::material(pugi::xml_node e, const Component& c, const char* element, int index, const char* type)
{
    pugi::xml_node m = text(e, element, c.materialName(index).empty() ? "Custom" : c.materialName(index));
    m.append_attribute("type") = type;
    m.append_attribute("density") = num(c.prop(index)).c_str();
}

void Writer::motorMount(pugi::xml_node e, const std::vector<OrkPlannedMotor>& motors, const Component& tube)
{
    pugi::xml_node mm = e.append_child("motormount");
    text(mm, "ignitionevent", "automatic");
    number(mm, "ignitiondelay", 0);
    number(mm, "overhang", tube.props().get("motor_overhang"));
    for (const OrkPlannedMotor& p : motors) {
        const Motor& motor = p.motor;
        pugi::xml_node m = mm.append_child("motor");
        m.append_attribute("configid") = p.configId.c_str();
        std::string type = motor.motorType;
        std::transform(type.begin(), type.end(), type.begin(), [](unsigned char ch) { return std::tolower(ch); });
        text(m, "type", type == "single-use" ? "single" : type.empty() ? "unknown" : type);
        text(m, "manufacturer", motor.manufacturer);
        if (!motor.digest.empty())
            text(m, "digest", motor.digest);
        text(m, "designation", motor.designation);
        number(m, "diameter", motor.diameter_m);
        number(m, "length", motor.length_m);
        // A plugged motor has no ejection charge: OpenRocket's delay "none".
        text(m, "delay", p.delay_s ? num(*p.delay_s) : std::string("none"));
    }
    for (const OrkPlannedMotor& p : motors) {
        pugi::xml_node ic = mm.append_child("ignitionconfiguration");
        ic.append_attribute("configid") = p.configId.c_str();
        text(ic, "ignitionevent", p.ignitionEvent);
        number(ic, "ignitiondelay", p.ignitionDelay_s);
    }
}

void Writer::component(pugi::xml_node parent, const Component& c)
{
    using T = ComponentType;
    const PropertySet& p = c.props();
    pugi::xml_node e;
    switch (c.type()) {
    case T::NoseCone:
    case T::Transition: {
        const auto& s = static_cast<const ShapedBody&>(c);
        const bool nose = c.type() == T::NoseCone;
        e = parent.append_child(nose ? "nosecone" : "transition");
        common(e, c, false);
        text(e, "finish", p.choiceName(Component::FinishP));
        material(e, c, "material", Component::DensityP, "bulk");
        number(e, "length", s.length());
        if (s.filled())
            text(e, "thickness", "filled");
        else
            number(e, "thickness", s.thickness());
        text(e, "shape", p.choiceName(ShapedBody::ShapeP));
        number(e, "shapeparameter", s.kappa());
        if (nose) {
            number(e, "aftradius", s.aftRadius());
            number(e, "aftshoulderradius", p.get("shoulder_radius"));
            number(e, "aftshoulderlength", p.get("shoulder_length"));
            number(e, "aftshoulderthickness", s.thickness());
            text(e, "aftshouldercapped", "false");
            text(e, "isflipped", "false");
        } else {
            text(e, "shapeclipped", "false");
            number(e, "foreradius", s.foreRadius());
            number(e, "aftradius", s.aftRadius());
            for (const char* end : {"fore", "aft"}) {
                const std::string k = end;
                number(e, (k + "shoulderradius").c_str(), p.get(k + "_shoulder_radius"));
                number(e, (k + "shoulderlength").c_str(), p.get(k + "_shoulder_length"));
                number(e, (k + "shoulderthickness").c_str(), s.thickness());
                text(e, (k + "shouldercapped").c_str(), "false");
            }
        }
        break;
    }
    case T::BodyTube:
    case T::InnerTube: {
        const bool body = c.type() == T::BodyTube;
        e = parent.append_child(body ? "bodytube" : "innertube");
        common(e, c, !body);
        if (body)
            text(e, "finish", p.choiceName(Component::FinishP));
        material(e, c, "material", Component::DensityP, "bulk");
        number(e, "length", c.length());
        if (body) {
            number(e, "thickness", p.get("thickness"));
            number(e, "radius", p.get("outer_radius"));
        } else {
            number(e, "outerradius", p.get("outer_radius"));
            number(e, "thickness", p.get("thickness"));
            // OpenRocket's names: "single", "double", "<N>-ring", "<N>-row" (its list holds a
            // fixed set of counts; another N is written the same way and OpenRocket may not know it).
            const int n = static_cast<int>(p.get("cluster_count"));
            const bool row = p.get("cluster_arrangement") == 1;
            text(e, "clusterconfiguration", n <= 1 ? "single" : n == 2 ? "double" : std::to_string(n) + (row ? "-row" : "-ring"));
            number(e, "clusterscale", p.get("cluster_scale"));
            number(e, "clusterrotation", radToDeg(p.get("cluster_rotation")));
        }
        if (const auto it = plan_.mounts.find(&c); it != plan_.mounts.end())
            motorMount(e, it->second, c);
        break;
    }
    case T::TrapezoidalFinSet:
    case T::EllipticalFinSet:
    case T::FreeformFinSet: {
        const auto& f = static_cast<const FinSet&>(c);
        e = parent.append_child(c.type() == T::TrapezoidalFinSet ? "trapezoidfinset"
                                : c.type() == T::EllipticalFinSet ? "ellipticalfinset"
                                                                   : "freeformfinset");
        common(e, c, true);
        number(e, "fincount", f.count());
        // OpenRocket 23+ reads the first fin's angle from <angleoffset>, older releases from <rotation>.
        number(e, "angleoffset", f.rotation_rad() * kDegreesPerRadian).append_attribute("method") = "relative";
        number(e, "rotation", f.rotation_rad() * kDegreesPerRadian);
        text(e, "finish", p.choiceName(Component::FinishP));
        material(e, c, "material", Component::DensityP, "bulk");
        number(e, "thickness", f.thickness());
        text(e, "crosssection", p.choiceName(FinSet::CrossSectionP));
        number(e, "cant", f.cant_rad() * kDegreesPerRadian);
        if (c.type() == T::TrapezoidalFinSet) {
            number(e, "rootchord", p.get("root_chord"));
            number(e, "tipchord", p.get("tip_chord"));
            number(e, "sweeplength", p.get("sweep"));
            number(e, "height", p.get("span"));
        } else if (c.type() == T::EllipticalFinSet) {
            number(e, "rootchord", p.get("root_chord"));
            number(e, "height", p.get("span"));
        } else {
            pugi::xml_node pts = e.append_child("finpoints");
            for (const auto& [x, y] : f.planformPoints()) {
                pugi::xml_node pt = pts.append_child("point");
                pt.append_attribute("x") = num(x).c_str();
                pt.append_attribute("y") = num(y).c_str();
            }
        }
        break;
    }
    case T::LaunchLug:
        e = parent.append_child("launchlug");
        common(e, c, true);
        text(e, "finish", p.choiceName(Component::FinishP));
        material(e, c, "material", Component::DensityP, "bulk");
        number(e, "radius", p.get("outer_radius"));
        number(e, "length", c.length());
        number(e, "thickness", p.get("thickness"));
        break;
    case T::TubeFinSet:
        e = parent.append_child("tubefinset");
        common(e, c, true);
        text(e, "finish", p.choiceName(Component::FinishP));
        material(e, c, "material", Component::DensityP, "bulk");
        number(e, "fincount", p.get("tube_count"));
        number(e, "rotation", radToDeg(p.get("angle")));
        if (p.get("auto_radius") != 0.0)
            text(e, "radius", "auto");
        else
            number(e, "radius", p.get("outer_radius"));
        number(e, "length", c.length());
        number(e, "thickness", p.get("thickness"));
        break;
    case T::RailButton:
        // A solid cylinder, as Loft models it: no neck, base or flange.
        e = parent.append_child("railbutton");
        number(e, "instancecount", p.get("count"));
        number(e, "instanceseparation", p.get("spacing"));
        common(e, c, true);
        text(e, "finish", p.choiceName(Component::FinishP));
        material(e, c, "material", Component::DensityP, "bulk");
        number(e, "outerdiameter", p.get("outer_diameter"));
        number(e, "innerdiameter", p.get("outer_diameter"));
        number(e, "height", p.get("height"));
        number(e, "baseheight", 0);
        number(e, "flangeheight", 0);
        number(e, "screwheight", 0);
        break;
    case T::CenteringRing:
    case T::Bulkhead: {
        const bool ring = c.type() == T::CenteringRing;
        e = parent.append_child(ring ? "centeringring" : "bulkhead");
        common(e, c, true);
        material(e, c, "material", Component::DensityP, "bulk");
        number(e, "length", c.length());
        if (p.get("outer_radius") > 0)
            number(e, "outerradius", p.get("outer_radius"));
        else
            text(e, "outerradius", "auto");
        if (ring)
            number(e, "innerradius", p.get("inner_radius"));
        break;
    }
    case T::MassComponent: {
        e = parent.append_child("masscomponent");
        common(e, c, true);
        number(e, "packedlength", p.get("length"));
        number(e, "packedradius", p.get("radius"));
        number(e, "mass", p.get("component_mass"));
        // Loft kinds -> OpenRocket's mass component types.
        static const char* const types[] = {"masscomponent", "altimeter", "battery", "payload",
                                            "masscomponent", "recoveryhardware", "tracker"};
        text(e, "masscomponenttype", types[std::clamp(static_cast<int>(p.get("kind")), 0, 6)]);
        break;
    }
    case T::Parachute:
    case T::Streamer: {
        const auto& r = static_cast<const RecoveryDevice&>(c);
        const bool chute = c.type() == T::Parachute;
        e = parent.append_child(chute ? "parachute" : "streamer");
        common(e, c, true);
        number(e, "packedlength", p.get("packed_length"));
        number(e, "packedradius", p.get("packed_radius"));
        number(e, "cd", r.cd());
        material(e, c, "material", Component::DensityP, "surface");
        // In DeployEvent's order.
        static const char* const events[] = {"apogee", "altitude", "ejection", "separation",
                                             "lowerstageseparation", "launch", "never"};
        auto deployment = [&](pugi::xml_node x, const Deployment& dep) {
            text(x, "deployevent", events[std::clamp(static_cast<int>(dep.event), 0, 6)]);
            number(x, "deployaltitude", dep.altitude_m);
            number(x, "deploydelay", dep.delay_s);
        };
        deployment(e, deploymentOf(r, {}));
        configurationRules(e, "deploymentconfiguration",
                           [&](const std::string& name) { return deploymentOf(r, name); }, deployment);
        if (chute) {
            number(e, "diameter", p.get("diameter"));
            number(e, "linecount", p.get("line_count"));
            number(e, "linelength", p.get("line_length"));
            material(e, c, "linematerial", Parachute::LineDensity, "line");
        } else {
            number(e, "striplength", p.get("strip_length"));
            number(e, "stripwidth", p.get("strip_width"));
        }
        break;
    }
    case T::PodSet:
    case T::BoosterSet: {
        // Radial distance from the axis ("free"), as Loft holds it (the reader's resolveSetRadii).
        const auto& set = static_cast<const PodSet&>(c);
        const bool booster = c.type() == T::BoosterSet;
        e = parent.append_child(booster ? "parallelstage" : "podset");
        common(e, c, true);
        number(e, "instancecount", set.instanceCount());
        number(e, "radiusoffset", set.radialDistance_m()).append_attribute("method") = "free";
        number(e, "angleoffset", set.angleOffset_rad() * kDegreesPerRadian).append_attribute("method") = "relative";
        if (booster) {
            const auto& b = static_cast<const BoosterSet&>(c);
            text(e, "separationevent", kSeparationEvents[std::clamp(b.separationEvent(), 0, 4)]);
            number(e, "separationdelay", b.separationDelay_s());
            separationRules(e, b);
        }
        break;
    }
    case T::Rocket:
    case T::Stage:
        return;
    }
    if (c.childCount() > 0) {
        pugi::xml_node sub = e.append_child("subcomponents");
        for (const auto& ch : c.children())
            component(sub, *ch);
    }
}

void Writer::simulation(pugi::xml_node sims, const Config& config, const OrkPlannedConfiguration& orConfig)
{
    const LaunchConditions& lc = config.settings.conditions;
    pugi::xml_node s = sims.append_child("simulation");
    s.append_attribute("status") = "outdated";
    text(s, "name", config.name);
    text(s, "simulator", "RK4Simulator");
    text(s, "calculator", "BarrowmanCalculator");
    pugi::xml_node c = s.append_child("conditions");
    text(c, "configid", orConfig.anyMotor ? orConfig.id : "");
    // OpenRocket's rod length is the distance the rocket moves on it (Design.h, RailExitChoice):
    // under Loft's aft-guide rule that is the rail less the aft guide's distance from the aft end.
    double rodTravel = lc.get(LaunchConditions::RailLength);
    if (lc.get(LaunchConditions::RailExit) == LaunchConditions::RailExitAftGuide) {
        const RocketGeometry g = buildGeometry(*design_.rocket);
        rodTravel = std::max(0.0, rodTravel - (g.length_m - g.aftGuideX_m));
    }
    number(c, "launchrodlength", rodTravel);
    text(c, "launchintowind", "false");
    number(c, "launchrodangle", lc.get(LaunchConditions::RailAngle) * kDegreesPerRadian);
    number(c, "launchroddirection", lc.get(LaunchConditions::RailAzimuth) * kDegreesPerRadian);
    number(c, "windaverage", lc.get(LaunchConditions::WindSpeed));
    number(c, "windturbulence", lc.get(LaunchConditions::Turbulence));
    number(c, "winddirection", lc.get(LaunchConditions::WindFrom));
    if (!lc.windLevels.empty()) {
        // Altitudes above sea level (OpenRocket's altituderef="msl"); one turbulence intensity.
        pugi::xml_node w = c.append_child("wind");
        w.append_attribute("model") = "multilevel";
        w.append_attribute("altituderef") = "msl";
        for (const auto& l : lc.windLevels) {
            pugi::xml_node wl = w.append_child("windlevel");
            wl.append_attribute("altitude") = num(l.altitude_m + lc.get(LaunchConditions::SiteElevation)).c_str();
            wl.append_attribute("speed") = num(l.speed_mps).c_str();
            wl.append_attribute("direction") = num(l.from_rad).c_str();
            wl.append_attribute("standarddeviation") = num(l.speed_mps * lc.get(LaunchConditions::Turbulence)).c_str();
        }
        text(c, "windmodeltype", "MultiLevel");
    }
    number(c, "launchaltitude", lc.get(LaunchConditions::SiteElevation));
    number(c, "launchlatitude", lc.get(LaunchConditions::Latitude) * kDegreesPerRadian);
    number(c, "launchlongitude", lc.get(LaunchConditions::Longitude) * kDegreesPerRadian);
    text(c, "geodeticmethod", "flat");
    pugi::xml_node atm = c.append_child("atmosphere");
    if (lc.get(LaunchConditions::UseSiteAtmosphere) != 0.0) {
        atm.append_attribute("model") = "extendedisa";
        number(atm, "basetemperature", lc.get(LaunchConditions::SiteTemperature));
        number(atm, "basepressure", lc.get(LaunchConditions::SitePressure));
    } else {
        atm.append_attribute("model") = "isa";
    }
    if (!lc.atmosphereTable.empty())
        warn("atmosphere", config.name + ": OpenRocket has no sounding table: the standard atmosphere is written");
    if (!lc.weatherFile.empty())
        warn("weather_file", config.name + ": OpenRocket has no weather file: '" + lc.weatherFile
                                 + "' is not written; the site and the wind above are");
    if (!std::isnan(lc.launchTime_s))
        warn("launch_time_utc", config.name + ": OpenRocket has no launch time: " + formatUtcTime(lc.launchTime_s)
                                    + " is not written");
    if (lc.hasLaunchWindow())
        warn("launch_time_window", config.name + ": OpenRocket has no Monte Carlo launch window: it is not written");
    number(c, "timestep", 0.05);
    number(c, "maxtime", config.settings.options.get(SimulationOptions::MaxTime));
}

void Writer::collectConfigs()
{
    const std::size_t n = std::max<std::size_t>(1, design_.simulations.size());
    for (std::size_t i = 0; i < n; ++i) {
        const bool active = design_.simulations.empty() || static_cast<int>(i) == design_.activeSimulation;
        Config c{design_.simulations.empty() ? std::string("Simulation 1") : design_.simulations[i].name,
                 design_.simulations.empty() ? design_ : simulationDesign(design_, static_cast<int>(i)),
                 {}};
        // The exact curve given for the active simulation, else the one the simulation holds,
        // else its reference by the rules of every design reference (sim/ResolvedDesign.h).
        if (active && activeMotor_)
            c.motor = *activeMotor_;
        else if (c.settings.motor)
            c.motor = *c.settings.motor;
        else if (!c.settings.motorRef.empty()) {
            try {
                c.motor = resolveMotorReference(c.settings.motorRef, design_.sourcePath);
            } catch (const InputError& e) {
                warn("motor", c.name + ": the motor is left out: " + e.what());
            }
        }
        if (c.motor && c.motor->digest.empty())
            warn("motor", c.name + ": " + c.motor->id()
                              + " has no OpenRocket digest: OpenRocket picks its curve by designation");
        if (c.settings.options.get(SimulationOptions::DragModel) != SimulationOptions::DragBuildUp)
            warn("drag model", c.name + ": OpenRocket computes the drag itself: the drag model choice is not written");
        configs_.push_back(std::move(c));
    }
}

std::string Writer::run()
{
    if (!design_.rocket)
        throw InputError({design_.sourcePath, 0, "rocket"}, "the design has no rocket");
    collectConfigs();
    std::vector<OrkSimulationMotor> motors;
    for (const Config& c : configs_)
        motors.push_back({c.settings.configuration, c.motor ? &*c.motor : nullptr,
                          c.settings.options.get(SimulationOptions::MotorPlugged) != 0,
                          c.settings.options.get(SimulationOptions::MotorDelay)});
    const std::size_t active = design_.simulations.empty() ? 0 : static_cast<std::size_t>(std::max(0, design_.activeSimulation));
    plan_ = planOrkConfigurations(design_, motors, active, warnings_);

    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version") = "1.0";
    decl.append_attribute("encoding") = "utf-8";
    pugi::xml_node root = doc.append_child("openrocket");
    root.append_attribute("version") = "1.8";
    root.append_attribute("creator") = "Loft";
    const Rocket& rocket = *design_.rocket;
    pugi::xml_node r = root.append_child("rocket");
    text(r, "name", rocket.name());
    if (!rocket.designer.empty())
        text(r, "designer", rocket.designer);
    if (!rocket.comment.empty())
        text(r, "comment", rocket.comment);
    for (std::size_t k = 0; k < plan_.configurations.size(); ++k) {
        const OrkPlannedConfiguration& pc = plan_.configurations[k];
        pugi::xml_node mc = r.append_child("motorconfiguration");
        mc.append_attribute("configid") = pc.id.c_str();
        // The active simulation's configuration is the one OpenRocket opens with.
        if (active < plan_.ofSimulation.size() && plan_.ofSimulation[active] == k)
            mc.append_attribute("default") = "true";
        if (!pc.name.empty())
            text(mc, "name", pc.name);
        for (std::size_t i = 0; i < pc.stageActive.size(); ++i) {
            pugi::xml_node st = mc.append_child("stage");
            st.append_attribute("number") = static_cast<int>(i);
            st.append_attribute("active") = pc.stageActive[i] ? "true" : "false";
        }
    }
    text(r, "referencetype", "maximum");
    auto assembly = [&](pugi::xml_node e, const Component& a) {
        if (a.prop(AssemblyOverrides::OverrideMassP) != 0.0) {
            number(e, "overridemass", a.prop(AssemblyOverrides::MassP));
            text(e, "overridesubcomponentsmass", "true");
        }
        if (a.prop(AssemblyOverrides::OverrideCgP) != 0.0) {
            number(e, "overridecg", a.prop(AssemblyOverrides::CgP));
            text(e, "overridesubcomponentscg", "true");
        }
        if (a.prop(AssemblyOverrides::OverrideCdP) != 0.0) {
            number(e, "overridecd", a.prop(AssemblyOverrides::CdP));
            text(e, "overridesubcomponentscd", "true");
        }
        if (a.prop(AssemblyOverrides::OverrideInertiaP) != 0.0)
            warn(a.name(), "OpenRocket has no inertia override: it is not written");
    };
    assembly(r, rocket);
    pugi::xml_node stages = r.append_child("subcomponents");
    for (const auto& s : rocket.children()) {
        pugi::xml_node st = stages.append_child("stage");
        text(st, "name", s->name());
        assembly(st, *s);
        // How it separates from the stage above (OpenRocket's separation rule of this stage).
        const auto& stage = static_cast<const Stage&>(*s);
        text(st, "separationevent", kSeparationEvents[std::clamp(static_cast<int>(stage.separationEvent()), 0, 4)]);
        number(st, "separationdelay", stage.separationDelay_s());
        separationRules(st, stage);
        pugi::xml_node parts = st.append_child("subcomponents");
        for (const auto& c : s->children())
            component(parts, *c);
    }
    pugi::xml_node sims = root.append_child("simulations");
    for (std::size_t i = 0; i < configs_.size(); ++i)
        simulation(sims, configs_[i], plan_.configurations[plan_.ofSimulation[i]]);
    std::ostringstream out;
    doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
    return out.str();
}

} // namespace

std::string serializeOrk(const Design& design, Warnings* warnings, const Motor* motor)
{
    return Writer(design, warnings, motor).run();
}

void writeOrkFile(const Design& design, const std::string& path, Warnings* warnings, const Motor* motor)
{
    writeFileAtomically(path, serializeOrk(design, warnings, motor));
}

} // namespace loft
