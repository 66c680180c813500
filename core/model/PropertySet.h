#pragma once
// A named, typed, range-checked set of numeric parameters. Every editable number of a component,
// of the launch conditions and of the simulation options lives in one of these, so that the
// .loft reader/writer, the UI's property panel, undo, and Monte Carlo sampling handle all of them
// the same way (one mechanism, no per-field code).
//
// Each value may carry a standard deviation `sigma` (>= 0, same unit), sampled by Monte Carlo.
#include "model/Quantity.h"

#include <functional>
#include <string>
#include <vector>

namespace loft {

struct PropertySpec {
    std::string key;     // stable identifier used in files and undo: "span", "root_chord"
    std::string label;   // human label: "Span", "Root chord"
    Quantity quantity = Quantity::Ratio;
    double defaultValue = 0;
    double min = 0;      // inclusive valid range, SI
    double max = 1e9;
    bool minExclusive = false;       // true: value must be > min (zero diameter is an error)
    std::vector<std::string> choices; // for Quantity::Choice: the file/display names
    std::string help;    // one-sentence tooltip
};

struct PropertyValue {
    double value = 0;
    double sigma = 0;
};

class PropertySet {
public:
    explicit PropertySet(const std::vector<PropertySpec>* specs);
    PropertySet(const PropertySet&) = default;
    PropertySet& operator=(const PropertySet&) = default;

    const std::vector<PropertySpec>& specs() const { return *specs_; }
    size_t size() const { return values_.size(); }
    // Index of a key, or -1 if this set has no such property.
    int indexOf(const std::string& key) const;
    bool has(const std::string& key) const { return indexOf(key) >= 0; }

    double get(int index) const { return values_[static_cast<size_t>(index)].value; }
    double get(const std::string& key) const;
    double sigma(int index) const { return values_[static_cast<size_t>(index)].sigma; }
    const PropertyValue& raw(int index) const { return values_[static_cast<size_t>(index)]; }

    // Sets a value after checking it against the spec (finite, in range, integral for Count,
    // 0/1 for Flag, a valid index for Choice). Throws InputError naming the field's label.
    void set(int index, double value);
    void set(const std::string& key, double value);
    void setSigma(int index, double sigma);
    // Sets without validation; for Monte Carlo draws that are already truncated to the range.
    void setUnchecked(int index, double value) { values_[static_cast<size_t>(index)].value = value; }

    // Checks `value` against spec `index` without storing it; returns an empty string if valid,
    // otherwise the reason ("must be greater than 0 m").
    std::string validate(int index, double value) const;
    // The same, with the range bounds written by `formatBound` (SI in, text out): the UI names
    // them in the field's display unit ("must be greater than 0 mm").
    std::string validate(int index, double value, const std::function<std::string(double si)>& formatBound) const;

    // Choice helpers: the choice name of the current value, and the index of a name (-1 if none).
    const std::string& choiceName(int index) const;
    int choiceIndex(int index, const std::string& name) const;

    bool operator==(const PropertySet& o) const;

private:
    const std::vector<PropertySpec>* specs_;
    std::vector<PropertyValue> values_;
};

} // namespace loft
