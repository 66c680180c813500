#include "montecarlo/DispersionPlan.h"

#include "atmosphere/Atmosphere.h"
#include "montecarlo/RandomStream.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

namespace loft {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const char* siUnit(Quantity q)
{
    return q == Quantity::Angle ? "rad" : fileUnit(q);
}

bool sampleable(Quantity q)
{
    return q != Quantity::Flag && q != Quantity::Choice;
}

double wrapAngle(double a)
{
    return std::remainder(a, 2 * M_PI);
}

// Applies a vector drawn as a signed magnitude (rail inclination and azimuth, wind speed and
// direction): property `magnitude` becomes |m| and `direction` turns by 180 deg when m < 0; a NaN
// m (magnitude not drawn) leaves both alone. The direction is then wrapped into [-pi, pi].
void applySignedVector(PropertySet& props, int magnitude, int direction, double m)
{
    if (!std::isnan(m)) {
        props.setUnchecked(magnitude, std::abs(m));
        if (m < 0)
            props.setUnchecked(direction, props.get(direction) + M_PI);
    }
    props.setUnchecked(direction, wrapAngle(props.get(direction)));
}

// The input of property `index` of `props`: key and label are the spec's with the given prefixes
// (a component name or a section), unit SI; the nominal value as mean, the property's own sigma,
// truncated to the property's valid range.
InputInfo propertyInput(const PropertySet& props, int index, const std::string& keyPrefix,
                        const std::string& labelPrefix)
{
    const PropertySpec& s = props.specs()[static_cast<size_t>(index)];
    InputInfo info;
    info.key = keyPrefix + s.key;
    info.label = labelPrefix + s.label;
    info.unit = siUnit(s.quantity);
    info.quantity = s.quantity;
    info.mean = props.get(index);
    info.sigma = props.sigma(index);
    info.min = s.min;
    info.max = s.max;
    return info;
}

// The default dispersion that also applies to launch condition `condition`, if there is one.
std::optional<DispersionSettings::Property> defaultDispersionOf(int condition)
{
    switch (condition) {
    case LaunchConditions::RailAngle: return DispersionSettings::RailAngle;
    case LaunchConditions::RailAzimuth: return DispersionSettings::RailAzimuth;
    case LaunchConditions::WindSpeed: return DispersionSettings::WindSpeed;
    case LaunchConditions::WindFrom: return DispersionSettings::WindDirection;
    case LaunchConditions::SiteTemperature: return DispersionSettings::SiteTemperature;
    case LaunchConditions::SitePressure: return DispersionSettings::SitePressure;
    default: return std::nullopt;
    }
}

} // namespace

void DispersionPlan::add(const InputInfo& info, const Entry& e)
{
    InputInfo i = info;
    std::string key = i.key;
    for (int n = 2; std::any_of(inputs_.begin(), inputs_.end(), [&](const InputInfo& o) { return o.key == key; }); ++n)
        key = i.key + "#" + std::to_string(n);
    i.key = key;
    Entry en = e;
    en.keyHash = fnv1a64(key);
    inputs_.push_back(i);
    entries_.push_back(en);
}

DispersionPlan::DispersionPlan(const Design& nominal)
{
    // The entry of property `index` (spec `s`) of a set: exclusive minimum and rounding of Count
    // values as the spec says.
    const auto propertyEntry = [](Target t, int component, int index, const PropertySpec& s) {
        return Entry{t, component, index, s.minExclusive, s.quantity == Quantity::Count};
    };
    // Adds every sampleable property of `props` with sigma > 0, in spec order.
    const auto addSampled = [&](const PropertySet& props, const std::string& keyPrefix,
                                const std::string& labelPrefix, Target t, int component) {
        for (int k = 0; k < static_cast<int>(props.size()); ++k) {
            const PropertySpec& s = props.specs()[static_cast<size_t>(k)];
            if (sampleable(s.quantity) && props.sigma(k) > 0)
                add(propertyInput(props, k, keyPrefix, labelPrefix), propertyEntry(t, component, k, s));
        }
    };

    // 1. Per-value sigmas of the component tree.
    std::vector<const Component*> parts;
    nominal.rocket->visit([&](const Component& c) { parts.push_back(&c); });
    bool hasRecovery = false;
    for (size_t ci = 0; ci < parts.size(); ++ci) {
        const Component& c = *parts[ci];
        hasRecovery = hasRecovery || c.type() == ComponentType::Parachute || c.type() == ComponentType::Streamer;
        addSampled(c.props(), c.name() + "/", c.name() + ": ", Target::ComponentProperty, static_cast<int>(ci));
    }

    // 2. Launch conditions: per-value sigmas, combined with the default dispersions where a
    // default exists for the same quantity.
    const DispersionSettings& ds = nominal.dispersion;
    const bool defaults = ds.get(DispersionSettings::Enabled) != 0.0;
    const auto defaultSigma = [&](DispersionSettings::Property p) { return defaults ? ds.get(p) : 0.0; };
    const LaunchConditions& lc = nominal.conditions;
    const PropertySet& cp = lc.props;
    const bool levels = !lc.windLevels.empty();
    // A weather file gives the air and the wind (it wins over the table, the site values and the
    // design's wind): those inputs would change nothing and are not drawn.
    const bool weather = !lc.weatherFile.empty();
    const bool table = !lc.atmosphereTable.empty() || weather;
    const bool turbulent = lc.get(LaunchConditions::Turbulence) > 0 || cp.sigma(LaunchConditions::Turbulence) > 0;
    const bool newTurbulence = defaults && ds.get(DispersionSettings::TurbulenceRealisation) != 0.0 && turbulent;
    if (!table) {
        const AirState isa = Atmosphere::standard().at(lc.get(LaunchConditions::SiteElevation));
        const bool site = lc.get(LaunchConditions::UseSiteAtmosphere) != 0.0;
        meanTemperature_K_ = site ? lc.get(LaunchConditions::SiteTemperature) : isa.temperature_K;
        meanPressure_Pa_ = site ? lc.get(LaunchConditions::SitePressure) : isa.pressure_Pa;
    }
    // Rail inclination and wind speed are drawn signed, symmetric about the nominal value (see
    // the header): bounded by [-max, max], never exclusive at the minimum.
    const auto drawSigned = [](InputInfo& info, Entry& e, const PropertySpec& s, Target t) {
        info.min = -s.max;
        e.minExclusive = false;
        e.target = t;
    };
    // Rail azimuth and wind direction are not truncated: they are wrapped when applied.
    const auto drawDirection = [](InputInfo& info, Entry& e, Target t) {
        info.min = -kInf;
        info.max = kInf;
        e.target = t;
    };
    // With wind levels the wind inputs are offsets of mean 0, added to every level.
    const auto asLevelOffset = [](InputInfo& info, const char* key, const char* label) {
        info.key = key;
        info.label = label;
        info.mean = 0;
    };
    for (int k = 0; k < static_cast<int>(cp.size()); ++k) {
        const PropertySpec& s = cp.specs()[static_cast<size_t>(k)];
        if (!sampleable(s.quantity))
            continue;
        Entry e = propertyEntry(Target::ConditionProperty, -1, k, s);
        InputInfo info = propertyInput(cp, k, "conditions/", "");
        // The own and the default sigma are independent errors of the same value.
        if (const auto d = defaultDispersionOf(k))
            info.sigma = std::hypot(cp.sigma(k), defaultSigma(*d));
        switch (k) {
        case LaunchConditions::RailAngle:
            drawSigned(info, e, s, Target::RailAngleSigned);
            break;
        case LaunchConditions::RailAzimuth:
            drawDirection(info, e, Target::RailAzimuth);
            break;
        case LaunchConditions::WindSpeed:
            if (weather)
                continue;
            drawSigned(info, e, s, levels ? Target::WindSpeedOffset : Target::WindSpeedSigned);
            if (levels)
                asLevelOffset(info, "conditions/wind_speed_offset", "Wind speed offset");
            break;
        case LaunchConditions::WindFrom:
            if (weather)
                continue;
            drawDirection(info, e, levels ? Target::WindFromOffset : Target::WindFrom);
            if (levels)
                asLevelOffset(info, "conditions/wind_direction_offset", "Wind direction offset");
            break;
        case LaunchConditions::SiteTemperature:
        case LaunchConditions::SitePressure: {
            if (table)
                continue;  // the atmosphere table rules
            const bool temperature = k == LaunchConditions::SiteTemperature;
            info.mean = temperature ? meanTemperature_K_ : meanPressure_Pa_;
            e.target = temperature ? Target::SiteTemperature : Target::SitePressure;
            break;
        }
        case LaunchConditions::TurbulenceSeed:
            if (newTurbulence) {
                info.label = "Turbulence seed";
                info.sigma = 0;
                info.mean = 0;
                info.min = 0;
                info.max = 4294967295.0;
                info.distribution = "seed";
                e.target = Target::TurbulenceSeed;
                add(info, e);
                continue;
            }
            break;
        default:
            break;
        }
        if (!(info.sigma > 0))
            continue;
        if (e.target == Target::SiteTemperature || e.target == Target::SitePressure)
            siteAtmosphereNeeded_ = true;
        add(info, e);
    }

    // The launch instant, uniform over the window: the weather of each run's own instant.
    if (!lc.weatherFile.empty() && lc.hasLaunchWindow() && lc.launchWindowEnd_s > lc.launchWindowStart_s) {
        InputInfo info;
        info.key = "conditions/launch_time";
        info.label = "Launch time";
        info.unit = "s";
        info.quantity = Quantity::Time;
        info.distribution = "uniform";
        info.min = lc.launchWindowStart_s;
        info.max = lc.launchWindowEnd_s;
        info.mean = 0.5 * (info.min + info.max);
        info.sigma = (info.max - info.min) / std::sqrt(12.0);
        add(info, Entry{Target::LaunchTime, -1, -1, false, false});
    }

    // 3. Simulation options.
    addSampled(nominal.options.props, "simulation/", "", Target::OptionProperty, -1);

    // 4. Default dispersions applied to the flight setup: scales of mean 1 truncated to (0, inf),
    // or offsets in metres of mean 0, unbounded. A zero sigma adds no input.
    if (!defaults)
        return;
    const auto setupInput = [&](Target t, DispersionSettings::Property p, const char* key, const char* label,
                                bool isScale) {
        const double sigma = ds.get(p);
        if (!(sigma > 0))
            return;
        InputInfo info;
        info.key = key;
        info.label = label;
        info.sigma = sigma;
        if (isScale) {
            info.mean = 1;
            info.min = 0;
        } else {
            info.unit = "m";
            info.quantity = Quantity::Length;
            info.mean = 0;
        }
        add(info, Entry{t, -1, -1, isScale, false});
    };
    const auto scale = [&](Target t, DispersionSettings::Property p, const char* key, const char* label) {
        setupInput(t, p, key, label, true);
    };
    const auto offset = [&](Target t, DispersionSettings::Property p, const char* key, const char* label) {
        setupInput(t, p, key, label, false);
    };
    scale(Target::ThrustScale, DispersionSettings::ThrustScaleRel, "thrust_scale", "Thrust scale");
    scale(Target::BurnTimeScale, DispersionSettings::BurnTimeScaleRel, "burn_time_scale", "Burn time scale");
    scale(Target::MotorMassScale, DispersionSettings::MotorMassRel, "motor_mass_scale", "Motor mass scale");
    scale(Target::RocketMassScale, DispersionSettings::RocketMassRel, "rocket_mass_scale", "Rocket mass scale");
    offset(Target::RocketCgShift, DispersionSettings::RocketCg, "rocket_cg_shift", "Rocket CG shift");
    scale(Target::CdScale, DispersionSettings::CdScaleRel, "cd_scale", "Drag scale");
    scale(Target::CnaScale, DispersionSettings::CnaScaleRel, "cna_scale", "Normal force scale");
    offset(Target::CpShift, DispersionSettings::CpShift, "cp_shift", "CP shift");
    if (hasRecovery)
        scale(Target::ChuteCdScale, DispersionSettings::ChuteCdRel, "chute_cd_scale", "Parachute C_D scale");
}

std::vector<double> DispersionPlan::draw(uint64_t seed, long run) const
{
    std::vector<double> v(entries_.size());
    for (size_t i = 0; i < entries_.size(); ++i) {
        const Entry& e = entries_[i];
        const InputInfo& in = inputs_[i];
        RandomStream rs = RandomStream::forRun(seed, run, e.keyHash);
        if (e.target == Target::TurbulenceSeed) {
            v[i] = static_cast<double>(rs.nextU64() >> 32);
            continue;
        }
        if (e.target == Target::LaunchTime) {
            v[i] = in.min + (in.max - in.min) * rs.uniformOpen();
            continue;
        }
        double x = rs.truncatedNormal(in.mean, in.sigma, in.min, in.max);
        if (e.integral) {
            x = std::clamp(std::round(x), std::ceil(in.min), std::floor(in.max));
            if (e.minExclusive && x <= in.min)
                x = std::floor(in.min) + 1;
        } else if (e.minExclusive && x <= in.min) {
            x = std::nextafter(in.min, kInf);
        }
        v[i] = x;
    }
    return v;
}

bool DispersionPlan::changesRocketOrOptions() const
{
    return std::any_of(entries_.begin(), entries_.end(), [](const Entry& e) {
        return e.target == Target::ComponentProperty || e.target == Target::OptionProperty;
    });
}

void DispersionPlan::applyToDesign(Design& d, const std::vector<double>& values) const
{
    if (changesRocketOrOptions()) {
        std::vector<Component*> parts;
        d.rocket->visitMutable([&](Component& c) { parts.push_back(&c); });
        for (size_t i = 0; i < entries_.size() && i < values.size(); ++i) {
            const Entry& e = entries_[i];
            if (e.target == Target::ComponentProperty)
                parts.at(static_cast<size_t>(e.component))->mutableProps().setUnchecked(e.property, values[i]);
            else if (e.target == Target::OptionProperty)
                d.options.props.setUnchecked(e.property, values[i]);
        }
    }
    applyToConditions(d.conditions, values);
}

void DispersionPlan::applyToConditions(LaunchConditions& c, const std::vector<double>& values) const
{
    PropertySet& cp = c.props;
    double railSigned = NAN, windSigned = NAN, speedOffset = 0, fromOffset = 0;
    bool railDispersed = false, windDispersed = false, levelsDispersed = false;
    for (size_t i = 0; i < entries_.size() && i < values.size(); ++i) {
        const Entry& e = entries_[i];
        const double x = values[i];
        switch (e.target) {
        case Target::ConditionProperty:
        case Target::TurbulenceSeed:
        case Target::SiteTemperature:
        case Target::SitePressure:
            cp.setUnchecked(e.property, x);
            break;
        case Target::LaunchTime: c.launchTime_s = x; break;
        case Target::RailAngleSigned: railSigned = x; railDispersed = true; break;
        case Target::RailAzimuth: cp.setUnchecked(e.property, x); railDispersed = true; break;
        case Target::WindSpeedSigned: windSigned = x; windDispersed = true; break;
        case Target::WindFrom: cp.setUnchecked(e.property, x); windDispersed = true; break;
        case Target::WindSpeedOffset: speedOffset = x; levelsDispersed = true; break;
        case Target::WindFromOffset: fromOffset = x; levelsDispersed = true; break;
        default: break;  // tree and options: applyToDesign; setup factors: setupDispersion()
        }
    }
    // Signed magnitudes: a negative draw points the other way (see the header). Directions are
    // wrapped only when dispersed, so an undispersed design flies exactly its own values.
    if (railDispersed)
        applySignedVector(cp, LaunchConditions::RailAngle, LaunchConditions::RailAzimuth, railSigned);
    if (windDispersed)
        applySignedVector(cp, LaunchConditions::WindSpeed, LaunchConditions::WindFrom, windSigned);
    if (levelsDispersed) {
        for (auto& l : c.windLevels) {
            const double s = l.speed_mps + speedOffset;
            l.speed_mps = std::abs(s);
            l.from_rad = wrapAngle(l.from_rad + fromOffset + (s < 0 ? M_PI : 0.0));
        }
    }
    if (siteAtmosphereNeeded_ && cp.get(LaunchConditions::UseSiteAtmosphere) == 0.0) {
        // The standard atmosphere at the site as the mean of the undispersed one of the pair.
        bool hasT = false, hasP = false;
        for (const Entry& e : entries_) {
            hasT = hasT || e.target == Target::SiteTemperature;
            hasP = hasP || e.target == Target::SitePressure;
        }
        if (!hasT)
            cp.setUnchecked(LaunchConditions::SiteTemperature, meanTemperature_K_);
        if (!hasP)
            cp.setUnchecked(LaunchConditions::SitePressure, meanPressure_Pa_);
        cp.setUnchecked(LaunchConditions::UseSiteAtmosphere, 1);
    }
}

SetupDispersion DispersionPlan::setupDispersion(const std::vector<double>& values) const
{
    SetupDispersion s;
    for (size_t i = 0; i < entries_.size() && i < values.size(); ++i) {
        const double x = values[i];
        switch (entries_[i].target) {
        case Target::ThrustScale: s.thrustScale = x; break;
        case Target::BurnTimeScale: s.burnTimeScale = x; break;
        case Target::MotorMassScale: s.motorMassScale = x; break;
        case Target::RocketMassScale: s.rocketMassScale = x; break;
        case Target::RocketCgShift: s.rocketCgShift_m = x; break;
        case Target::CdScale: s.cdScale = x; break;
        case Target::CnaScale: s.cnaScale = x; break;
        case Target::CpShift: s.cpShift_m = x; break;
        case Target::ChuteCdScale: s.chuteCdScale = x; break;
        default: break;
        }
    }
    return s;
}

} // namespace loft
