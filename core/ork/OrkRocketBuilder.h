#pragma once
// Internals of the .ork rocket reader (OrkRocketReader.h), shared by its three source files:
// OrkRocketBuilder.cpp (the tree, stand-ins, motors, stages), OrkComponentReaders.cpp (one
// reader per OpenRocket component) and OrkTreePasses.cpp (automatic radii, fin tabs and
// fillets, mass overrides, once the tree is complete). Not part of the ork domain's API.
#include "model/Rocket.h"

#include "util/Angles.h"
#include "ork/OrkRocketReader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace loft::ork_detail {


// Elements read silently (cosmetic, or handled by the common reader).
const std::set<std::string>& ignoredElements();
// OpenRocket's axial method name -> Loft's AxialMethod, -1 if unknown.
int axialMethodIndex(const std::string& m);
// Tubes in an OpenRocket cluster configuration ("single", "4-ring", ...); 0 if unknown.
int clusterCount(const std::string& name);
// Total mass properties of c and everything below it, about c's fore end.
MassProperties subtreeMass(const Component& c);
// Multiplies the mass of c and every part below it by f, keeping each part's CG.
void scaleSubtreeMass(Component& c, double f);
// Cross-section area of one concave fillet of radius r between a flat fin and a tube of
// radius R (OrkTreePasses.cpp).
double filletArea(double r, double R);
// A stage's or the rocket's mass/CG override turned into overrides of its parts.
void materializeAssemblyOverride(Component& a);

struct Overrides {
    std::optional<double> mass, cg;
    bool subMass = false, subCg = false;
};

struct FinExtras {
    double tabHeight = 0, tabLength = 0, tabOffset = 0;
    std::string tabRelativeTo = "front";
    double filletRadius = 0, filletDensity = 0;
};

// Ends of a body part whose radius is automatic.
struct AutoRadius {
    bool fore = false, aft = false;
};

class OrkRocketBuilder {
public:
    OrkRocketBuilder(const OrkXmlContext& ctx, const OrkConfiguration& config)
        : ctx_(ctx), config_(config)
    {
    }

    OrkRocket build(const pugi::xml_node& rocketEl);

private:
    const OrkXmlContext& ctx_;
    const OrkConfiguration& config_;
    OrkRocket out_;
    int nextStage_ = 0;
    std::map<const Component*, Overrides> overrides_;
    std::map<const Component*, int> clusters_;
    std::map<const Component*, AutoRadius> autoRadius_;
    std::map<const Component*, FinExtras> finExtras_;
    std::map<const Component*, double> engineBlocks_;   // ring -> wall thickness
    std::set<const Component*> ringInnerAuto_, couplerOuterAuto_;
    Warnings unusable_;       // values a part could not use (set/setFrom), for "left out" messages
    Warnings droppedBodies_;  // nose cones, body tubes, transitions left out, and why

    // ---- helpers ----
    std::string label(const pugi::xml_node& e) const
    {
        const std::string name = e.child_value("name");
        return std::string(e.name()) + (name.empty() ? "" : " '" + name + "'");
    }
    void warn(const pugi::xml_node& e, const std::string& msg) const { ctx_.warn(e, label(e), msg); }

    // Sets a property; an out-of-range value is clamped into range with a warning. Returns
    // false (with a warning) when the value cannot be used at all (a zero where the part needs
    // a positive size), leaving the default.
    bool set(Component& c, const char* key, double v, const pugi::xml_node& where)
    {
        PropertySet& p = c.mutableProps();
        const int i = p.indexOf(key);
        if (i < 0)
            return false;
        const std::string why = p.validate(i, v);
        if (why.empty()) {
            p.set(i, v);
            return true;
        }
        const PropertySpec& s = p.specs()[static_cast<std::size_t>(i)];
        if (!std::isfinite(v) || (s.minExclusive && v <= s.min)) {
            warn(where, s.label + " " + why + "; the part cannot use it");
            unusable_.push_back({{ctx_.fileName(), ctx_.lineOf(where), label(where)}, s.label + " " + why});
            return false;
        }
        double clamped = std::clamp(v, s.min, s.max);
        if (s.quantity == Quantity::Count || s.quantity == Quantity::Choice)
            clamped = std::round(clamped);
        warn(where, s.label + " " + why + "; clamped to " + std::to_string(clamped));
        p.set(i, clamped);
        return true;
    }
    bool setFrom(Component& c, const char* key, const pugi::xml_node& e, const char* element, double scale = 1)
    {
        const auto v = ctx_.number(e, element);
        if (v)
            return set(c, key, *v * scale, e.child(element));
        const pugi::xml_node x = e.child(element);
        unusable_.push_back({{ctx_.fileName(), ctx_.lineOf(x ? x : e), label(e)},
                             x ? std::string("<") + element + "> '" + x.text().get() + "' is not a number"
                               : std::string("no <") + element + ">"});
        return false;
    }

    void readCommon(Component& c, const pugi::xml_node& e, bool positioned = true);
    void readMaterial(Component& c, const pugi::xml_node& e, const char* element, const char* densityKey);
    void readOverrides(Component& c, const pugi::xml_node& e);
    void warnUnknown(const pugi::xml_node& e, std::initializer_list<const char*> known);

    std::unique_ptr<Component> make(const pugi::xml_node& e, int stageNumber, bool standIn);
    void addChildren(Component& c, const pugi::xml_node& e, int stageNumber, bool standIn);
    // Adds c (read from e) to parent; `previous` is the part read from the element before e.
    Component* addTo(Component& parent, std::unique_ptr<Component> c, const pugi::xml_node& e,
                     const Component* previous = nullptr);
    std::unique_ptr<Component> makeStandIn(Component& c);
    void replacePluggedEjection(Rocket& rocket);
    // A <podset> or <parallelstage> (booster) as a PodSet / BoosterSet with its body parts.
    std::unique_ptr<Component> instanceSet(const pugi::xml_node& e, int stageNumber, bool booster);
    // OpenRocket's radial position of each set (method, offset), resolved into the set's
    // radial_distance once the radii are known (resolveSetRadii).
    std::map<const Component*, std::pair<std::string, double>> setRadii_;
    int inSet_ = 0;  // > 0 while the parts of a pod or booster set are read
    void resolveSetRadii(Component& root);
    int countStages(const pugi::xml_node& e) const;

    std::unique_ptr<Component> noseCone(const pugi::xml_node& e);
    std::unique_ptr<Component> transition(const pugi::xml_node& e, bool flippedNose);
    std::unique_ptr<Component> bodyTube(const pugi::xml_node& e, int stageNumber, bool standIn);
    std::unique_ptr<Component> innerTube(const pugi::xml_node& e, int stageNumber, bool standIn, bool coupler);
    std::unique_ptr<Component> finSet(const pugi::xml_node& e);
    std::unique_ptr<Component> launchLug(const pugi::xml_node& e);
    std::unique_ptr<Component> tubeFinSet(const pugi::xml_node& e);
    std::unique_ptr<Component> railButton(const pugi::xml_node& e);
    std::unique_ptr<Component> ring(const pugi::xml_node& e, bool engineBlock);
    std::unique_ptr<Component> bulkhead(const pugi::xml_node& e);
    std::unique_ptr<Component> massComponent(const pugi::xml_node& e, bool shockCord);
    std::unique_ptr<Component> recovery(const pugi::xml_node& e, bool parachute);
    void readMotorMount(Component& tube, const pugi::xml_node& e, int stageNumber, bool standIn, int cluster);
    // Into a Stage's or BoosterSet's separation_event and separation_delay.
    void readSeparation(Component& stage, const pugi::xml_node& stageElement);
    void addShoulder(Component& body, const pugi::xml_node& e, const char* prefix, bool fore,
                     double bodyThickness, bool filled);

    // ---- passes over a finished tree ----
    void finishTree(Component& root);
    void resolveBodyRadii(Component& root);
    void resolveInnerRadii(Component& root);
    void limitWalls(Component& root);
    void addFinExtras(Component& root);
    void applyMassOverrides(Component& c);
    void forget(const Component& root);
};

} // namespace loft::ork_detail
