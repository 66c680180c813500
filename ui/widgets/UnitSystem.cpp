#include "widgets/UnitSystem.h"

#include "util/Angles.h"

#include <QSettings>

#include <cmath>

namespace loft::ui {

namespace {
// Exact conversion factors (NIST SP 811, appendix B): 1 in = 0.0254 m, 1 lb = 0.45359237 kg,
// 1 oz = 1/16 lb, 1 inHg = 3386.389 Pa.
constexpr double kInch = 0.0254;
constexpr double kFoot = 0.3048;
constexpr double kPound = 0.45359237;
constexpr double kOunce = kPound / 16;
constexpr double kInHg = 3386.389;
} // namespace

UnitSystem& UnitSystem::instance()
{
    static UnitSystem* u = new UnitSystem;
    return *u;
}

UnitSystem::UnitSystem(QObject* parent) : QObject(parent)
{
    const int s = QSettings().value("units/system", int(Metric)).toInt();
    system_ = s == Imperial ? Imperial : Metric;
}

void UnitSystem::setSystem(System s)
{
    if (s == system_)
        return;
    system_ = s;
    QSettings().setValue("units/system", int(s));
    emit changed();
}

LengthScale UnitSystem::lengthScale(const PropertySpec& spec)
{
    const std::string& k = spec.key;
    const bool distance = k.find("rail_length") != std::string::npos
                          || k.find("elevation") != std::string::npos
                          || k.find("altitude") != std::string::npos;
    return distance ? LengthScale::Distance : LengthScale::Part;
}

DisplayUnit UnitSystem::unit(Quantity q, LengthScale scale) const
{
    DisplayUnit u = systemUnit(q, scale);
    u.quantity = q;
    return u;
}

DisplayUnit UnitSystem::systemUnit(Quantity q, LengthScale scale) const
{
    const bool metric = system_ == Metric;
    switch (q) {
    case Quantity::Length:
        if (scale == LengthScale::Distance)
            return metric ? DisplayUnit{"m", 1, 0, 2} : DisplayUnit{"ft", 1 / kFoot, 0, 1};
        return metric ? DisplayUnit{"mm", 1000, 0, 2} : DisplayUnit{"in", 1 / kInch, 0, 3};
    case Quantity::Mass:
        return metric ? DisplayUnit{"g", 1000, 0, 1} : DisplayUnit{"oz", 1 / kOunce, 0, 2};
    case Quantity::Angle: return {QString::fromUtf8("\u00b0"), kDegreesPerRadian, 0, 2};
    case Quantity::Density:
        return metric ? DisplayUnit{QString::fromUtf8("kg/m\u00b3"), 1, 0, 1}
                      : DisplayUnit{QString::fromUtf8("lb/ft\u00b3"), kFoot * kFoot * kFoot / kPound, 0, 3};
    case Quantity::SurfaceDensity:
        return metric ? DisplayUnit{QString::fromUtf8("g/m\u00b2"), 1000, 0, 1}
                      : DisplayUnit{QString::fromUtf8("oz/ft\u00b2"), kFoot * kFoot / kOunce, 0, 3};
    case Quantity::LinearDensity:
        return metric ? DisplayUnit{"g/m", 1000, 0, 2} : DisplayUnit{"oz/ft", kFoot / kOunce, 0, 4};
    case Quantity::Time: return {"s", 1, 0, 3};
    case Quantity::Speed:
        return metric ? DisplayUnit{"m/s", 1, 0, 2} : DisplayUnit{"ft/s", 1 / kFoot, 0, 1};
    case Quantity::Temperature:
        return metric ? DisplayUnit{QString::fromUtf8("\u00b0C"), 1, -273.15, 1}
                      : DisplayUnit{QString::fromUtf8("\u00b0F"), 1.8, -459.67, 1};
    case Quantity::Pressure:
        return metric ? DisplayUnit{"hPa", 0.01, 0, 1} : DisplayUnit{"inHg", 1 / kInHg, 0, 3};
    case Quantity::Inertia:
        return metric ? DisplayUnit{QString::fromUtf8("kg\u00b7m\u00b2"), 1, 0, 5}
                      : DisplayUnit{QString::fromUtf8("lb\u00b7in\u00b2"), 1 / (kPound * kInch * kInch), 0, 2};
    case Quantity::Ratio: return {"", 1, 0, 4};
    case Quantity::Count:
    case Quantity::Flag:
    case Quantity::Choice: return {"", 1, 0, 0};
    }
    return {};
}

QString UnitSystem::format(double si, Quantity q, LengthScale scale) const
{
    const DisplayUnit u = unit(q, scale);
    QString n = QString::number(u.toDisplay(si), 'f', u.decimals);
    // A tiny negative value rounds to "-0.00": show it as the zero it is.
    if (n.startsWith('-') && n.count('0') == n.size() - 1 - (n.contains('.') ? 1 : 0))
        n.remove(0, 1);
    return u.symbol.isEmpty() ? n : n + QChar(0x00a0) + u.symbol;
}

std::vector<DisplayUnit> UnitSystem::typedUnits(Quantity q)
{
    // {symbol, display per SI, offset}; the first symbol of a unit is the one messages name.
    auto u = [q](const char* symbol, double factor, double offset = 0) {
        DisplayUnit d{QString::fromUtf8(symbol), factor, offset, 3};
        d.quantity = q;
        return d;
    };
    switch (q) {
    case Quantity::Length:
        return {u("mm", 1000), u("cm", 100), u("m", 1), u("km", 1e-3), u("in", 1 / kInch),
                u("\"", 1 / kInch), u("ft", 1 / kFoot), u("'", 1 / kFoot), u("yd", 1 / (3 * kFoot)),
                u("mi", 1 / 1609.344)};
    case Quantity::Mass:
        return {u("mg", 1e6), u("g", 1000), u("kg", 1), u("oz", 1 / kOunce), u("lb", 1 / kPound),
                u("lbs", 1 / kPound)};
    case Quantity::Angle:
        return {u("\u00b0", kDegreesPerRadian), u("deg", kDegreesPerRadian), u("rad", 1)};
    case Quantity::Time: return {u("ms", 1000), u("s", 1), u("min", 1.0 / 60)};
    case Quantity::Speed:
        return {u("m/s", 1), u("km/h", 3.6), u("ft/s", 1 / kFoot), u("mph", 3600 / 1609.344),
                u("kn", 3600.0 / 1852), u("kt", 3600.0 / 1852)};
    case Quantity::Temperature:
        return {u("\u00b0C", 1, -273.15), u("C", 1, -273.15), u("degC", 1, -273.15),
                u("\u00b0F", 1.8, -459.67), u("F", 1.8, -459.67), u("degF", 1.8, -459.67), u("K", 1)};
    case Quantity::Pressure:
        // 1 psi = 6894.757 Pa, 1 atm = 101325 Pa (NIST SP 811, appendix B).
        return {u("Pa", 1), u("hPa", 0.01), u("kPa", 1e-3), u("mbar", 0.01), u("bar", 1e-5),
                u("psi", 1 / 6894.757), u("inHg", 1 / kInHg), u("atm", 1 / 101325.0)};
    case Quantity::Density:
        return {u("kg/m\u00b3", 1), u("g/cm\u00b3", 1e-3), u("lb/ft\u00b3", kFoot * kFoot * kFoot / kPound),
                u("lb/in\u00b3", kInch * kInch * kInch / kPound), u("oz/in\u00b3", kInch * kInch * kInch / kOunce)};
    case Quantity::SurfaceDensity:
        return {u("g/m\u00b2", 1000), u("kg/m\u00b2", 1), u("oz/ft\u00b2", kFoot * kFoot / kOunce),
                u("oz/yd\u00b2", 9 * kFoot * kFoot / kOunce)};
    case Quantity::LinearDensity:
        return {u("g/m", 1000), u("kg/m", 1), u("oz/ft", kFoot / kOunce), u("oz/yd", 3 * kFoot / kOunce),
                u("lb/ft", kFoot / kPound)};
    case Quantity::Inertia:
        return {u("kg\u00b7m\u00b2", 1), u("g\u00b7cm\u00b2", 1e7), u("lb\u00b7in\u00b2", 1 / (kPound * kInch * kInch)),
                u("oz\u00b7in\u00b2", 1 / (kOunce * kInch * kInch)), u("lb\u00b7ft\u00b2", 1 / (kPound * kFoot * kFoot))};
    case Quantity::Ratio:
    case Quantity::Count:
    case Quantity::Flag:
    case Quantity::Choice: return {};
    }
    return {};
}

namespace {
// One spelling per unit: lower case, no spaces, dots or carets, and superscripts as digits.
QString normalisedSymbol(QString s)
{
    s.replace(QChar(0x00b2), '2').replace(QChar(0x00b3), '3');
    s.remove(QChar(0x00b7)).remove('*').remove('^').remove(' ').remove('.');
    return s.toLower();
}
} // namespace

bool UnitSystem::findTypedUnit(Quantity q, const QString& symbol, DisplayUnit* out)
{
    const QString want = normalisedSymbol(symbol);
    // Case matters only where it tells units apart: none of the lists has two symbols that differ
    // by case alone, so a case-insensitive match is unambiguous.
    for (const DisplayUnit& u : typedUnits(q))
        if (normalisedSymbol(u.symbol) == want) {
            *out = u;
            return true;
        }
    return false;
}

QString UnitSystem::quantityName(Quantity q)
{
    switch (q) {
    case Quantity::Length: return tr("length");
    case Quantity::Mass: return tr("mass");
    case Quantity::Angle: return tr("angle");
    case Quantity::Density: return tr("density");
    case Quantity::SurfaceDensity: return tr("surface density");
    case Quantity::LinearDensity: return tr("linear density");
    case Quantity::Time: return tr("time");
    case Quantity::Speed: return tr("speed");
    case Quantity::Temperature: return tr("temperature");
    case Quantity::Pressure: return tr("pressure");
    case Quantity::Inertia: return tr("moment of inertia");
    case Quantity::Ratio:
    case Quantity::Count:
    case Quantity::Flag:
    case Quantity::Choice: return {};
    }
    return {};
}

} // namespace loft::ui
