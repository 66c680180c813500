#include "model/PropertySet.h"

#include "util/InputError.h"

#include <cmath>
#include <sstream>

namespace loft {

PropertySet::PropertySet(const std::vector<PropertySpec>* specs) : specs_(specs)
{
    values_.reserve(specs->size());
    for (const auto& s : *specs)
        values_.push_back({s.defaultValue, 0.0});
}

int PropertySet::indexOf(const std::string& key) const
{
    for (size_t i = 0; i < specs_->size(); ++i)
        if ((*specs_)[i].key == key)
            return static_cast<int>(i);
    return -1;
}

double PropertySet::get(const std::string& key) const
{
    const int i = indexOf(key);
    if (i < 0)
        throw InputError({"", 0, key}, "no such property");
    return get(i);
}

static std::string formatInFileUnit(double si, Quantity q)
{
    std::ostringstream s;
    s << si * fileScale(q);
    const std::string unit = fileUnit(q);
    if (!unit.empty())
        s << " " << unit;
    return s.str();
}

std::string PropertySet::validate(int index, double value) const
{
    return validate(index, value, nullptr);
}

std::string PropertySet::validate(int index, double value,
                                  const std::function<std::string(double si)>& formatBound) const
{
    const PropertySpec& s = (*specs_)[static_cast<size_t>(index)];
    if (!std::isfinite(value))
        return "must be a finite number";
    if (s.quantity == Quantity::Flag && value != 0.0 && value != 1.0)
        return "must be 0 or 1";
    if (s.quantity == Quantity::Choice) {
        if (value != std::floor(value) || value < 0 || value >= static_cast<double>(s.choices.size()))
            return "is not one of the allowed choices";
        return {};
    }
    if (s.quantity == Quantity::Count && value != std::floor(value))
        return "must be a whole number";
    if (s.minExclusive ? !(value > s.min) : !(value >= s.min))
        return std::string("must be ") + (s.minExclusive ? "greater than " : "at least ")
               + (formatBound ? formatBound(s.min) : formatInFileUnit(s.min, s.quantity));
    if (value > s.max)
        return "must be at most " + (formatBound ? formatBound(s.max) : formatInFileUnit(s.max, s.quantity));
    return {};
}

void PropertySet::set(int index, double value)
{
    const std::string why = validate(index, value);
    if (!why.empty())
        throw InputError({"", 0, (*specs_)[static_cast<size_t>(index)].label}, why);
    values_[static_cast<size_t>(index)].value = value;
}

void PropertySet::set(const std::string& key, double value)
{
    const int i = indexOf(key);
    if (i < 0)
        throw InputError({"", 0, key}, "no such property");
    set(i, value);
}

void PropertySet::setSigma(int index, double sigma)
{
    if (!std::isfinite(sigma) || sigma < 0)
        throw InputError({"", 0, (*specs_)[static_cast<size_t>(index)].label},
                         "standard deviation must be a finite number >= 0");
    values_[static_cast<size_t>(index)].sigma = sigma;
}

const std::string& PropertySet::choiceName(int index) const
{
    const PropertySpec& s = (*specs_)[static_cast<size_t>(index)];
    return s.choices.at(static_cast<size_t>(get(index)));
}

int PropertySet::choiceIndex(int index, const std::string& name) const
{
    const PropertySpec& s = (*specs_)[static_cast<size_t>(index)];
    for (size_t i = 0; i < s.choices.size(); ++i)
        if (s.choices[i] == name)
            return static_cast<int>(i);
    return -1;
}

bool PropertySet::operator==(const PropertySet& o) const
{
    if (specs_ != o.specs_ || values_.size() != o.values_.size())
        return false;
    for (size_t i = 0; i < values_.size(); ++i)
        if (values_[i].value != o.values_[i].value || values_[i].sigma != o.values_[i].sigma)
            return false;
    return true;
}

} // namespace loft
