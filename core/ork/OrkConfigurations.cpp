// The motor configurations an .ork file lists, with the names OpenRocket shows for them
// (OrkFlightBuilder.h: readOrkConfigurations).
//
// OpenRocket shows a configuration by its <name>; one without a name by its motors, fore to
// aft, each as its designation and delay ("C6-7"; "P" for a plugged motor, delay "none")
// joined by "; " in brackets: "[C6-7; B6-0]" (the names OpenRocket 23+ itself writes, e.g.
// "[I59WN-P; I357T-14]" in Two stage high power rocket.ork). Only the motors of the stages the
// configuration flies are named.
#include "ork/OrkFlightBuilder.h"

#include <functional>
#include <set>

namespace loft {

namespace {

// A stage of the tree (a <motorconfiguration>'s <stage number=...> is not one).
bool isStage(const pugi::xml_node& e)
{
    const std::string n = e.name();
    return (n == "stage" || n == "parallelstage") && std::string(e.parent().name()) == "subcomponents";
}

// Calls f(motor element, stage number) for every <motor> under `e` in document order; stages
// (axial and parallel) are numbered depth-first from the nose, as the rocket reader numbers
// them (OrkRocketReader.h).
void forEachMotor(const pugi::xml_node& e, int stage, int& next,
                  const std::function<void(const pugi::xml_node&, int)>& f)
{
    for (const pugi::xml_node& ch : e.children()) {
        if (ch.type() != pugi::node_element)
            continue;
        int s = stage;
        if (isStage(ch))
            s = next++;
        if (std::string(ch.name()) == "motor" && std::string(e.name()) == "motormount")
            f(ch, stage);
        else
            forEachMotor(ch, s, next, f);
    }
}

// The stages a configuration switches off include those inside a switched-off one.
bool flies(const OrkConfiguration& c, const pugi::xml_node& motor, int stage, const pugi::xml_node& rocket)
{
    if (!c.isStageActive(stage))
        return false;
    // Enclosing stages: their numbers by the same depth-first count.
    int next = 0;
    bool active = true;
    std::function<bool(const pugi::xml_node&)> walk = [&](const pugi::xml_node& e) {
        for (const pugi::xml_node& ch : e.children()) {
            if (ch.type() != pugi::node_element)
                continue;
            if (ch == motor)
                return true;
            if (isStage(ch)) {
                const int n = next++;
                const bool before = active;
                active = active && c.isStageActive(n);
                if (walk(ch))
                    return true;
                active = before;
            } else if (walk(ch)) {
                return true;
            }
        }
        return false;
    };
    return walk(rocket) && active;
}

std::string defaultName(const OrkConfiguration& c, const pugi::xml_node& rocket)
{
    std::string names;
    int next = 0;
    forEachMotor(rocket, -1, next, [&](const pugi::xml_node& m, int stage) {
        if (c.id != m.attribute("configid").value() || !flies(c, m, stage, rocket))
            return;
        names += (names.empty() ? "" : "; ") + OrkXmlContext::text(m, "designation").value_or("?") + "-"
                 + orkDelayText(OrkXmlContext::text(m, "delay").value_or("none"), "P");
    });
    return "[" + (names.empty() ? std::string("No motors") : names) + "]";
}

} // namespace

std::vector<OrkConfigurationEntry> readOrkConfigurations(const pugi::xml_node& rocket,
                                                         const pugi::xml_node& simulations)
{
    std::vector<std::string> ids;
    std::set<std::string> seen;
    auto add = [&](const std::string& id) {
        if (!id.empty() && seen.insert(id).second)
            ids.push_back(id);
    };
    for (const pugi::xml_node& m : rocket.children("motorconfiguration"))
        add(m.attribute("configid").value());
    int next = 0;
    forEachMotor(rocket, -1, next, [&](const pugi::xml_node& m, int) { add(m.attribute("configid").value()); });
    for (const pugi::xml_node& s : simulations.children("simulation"))
        add(s.child("conditions").child_value("configid"));

    std::vector<OrkConfigurationEntry> out;
    std::set<std::string> names;
    for (const std::string& id : ids) {
        OrkConfigurationEntry e;
        e.config = readOrkConfiguration(rocket, id);
        const std::string base = e.config.name.empty() ? defaultName(e.config, rocket) : e.config.name;
        // OpenRocket lets two configurations share a name; a design's names are unique.
        e.shownName = base;
        for (int k = 2; names.count(e.shownName); ++k)
            e.shownName = base + " (" + std::to_string(k) + ")";
        names.insert(e.shownName);
        out.push_back(std::move(e));
    }
    return out;
}

} // namespace loft
