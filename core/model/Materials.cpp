#include "model/Materials.h"

#include <cmath>

namespace loft {

const std::vector<Material>& materials(MaterialKind kind)
{
    using K = MaterialKind;
    // Densities of OpenRocket's built-in database (see Materials.h).
    static const std::vector<Material> bulk{
        {"Acrylic", K::Bulk, 1190},          {"Aluminum", K::Bulk, 2700},
        {"Balsa", K::Bulk, 170},             {"Basswood", K::Bulk, 500},
        {"Birch", K::Bulk, 670},             {"Blue tube", K::Bulk, 1300},
        {"Brass", K::Bulk, 8600},            {"Cardboard", K::Bulk, 680},
        {"Carbon fiber", K::Bulk, 1780},     {"Cork", K::Bulk, 240},
        {"Delrin", K::Bulk, 1420},           {"Depron (XPS)", K::Bulk, 40},
        {"Fiberglass", K::Bulk, 1850},       {"Kraft phenolic", K::Bulk, 950},
        {"Maple", K::Bulk, 755},             {"Nylon", K::Bulk, 1150},
        {"Paper (office)", K::Bulk, 820},    {"Pine", K::Bulk, 530},
        {"PLA - 100% infill", K::Bulk, 1250}, {"PETG - 100% infill", K::Bulk, 1250},
        {"ABS - 100% infill", K::Bulk, 1050}, {"Plywood (birch)", K::Bulk, 630},
        {"Polycarbonate (Lexan)", K::Bulk, 1200}, {"Polystyrene", K::Bulk, 1050},
        {"PVC", K::Bulk, 1390},              {"Quantum tubing", K::Bulk, 1050},
        {"Spruce", K::Bulk, 450},            {"Steel", K::Bulk, 7850},
        {"Styrofoam (generic EPS)", K::Bulk, 20}, {"Titanium", K::Bulk, 4500},
    };
    static const std::vector<Material> surface{
        {"Ripstop nylon", K::Surface, 0.067},  {"Mylar", K::Surface, 0.021},
        {"Polyethylene (thin)", K::Surface, 0.015}, {"Polyethylene (heavy)", K::Surface, 0.040},
        {"Silk", K::Surface, 0.060},           {"Paper (office)", K::Surface, 0.080},
        {"Cellophane", K::Surface, 0.018},     {"Cr\u00eape paper", K::Surface, 0.025},
    };
    static const std::vector<Material> line{
        {"Thread (heavy-duty)", K::Line, 0.0003},
        {"Elastic cord (round 2 mm, 1/16 in)", K::Line, 0.0018},
        {"Elastic cord (flat 6 mm, 1/4 in)", K::Line, 0.0043},
        {"Elastic cord (flat 12 mm, 1/2 in)", K::Line, 0.008},
        {"Braided nylon (2 mm, 1/16 in)", K::Line, 0.001},
        {"Braided nylon (3 mm, 1/8 in)", K::Line, 0.0035},
        {"Tubular nylon (11 mm, 7/16 in)", K::Line, 0.013},
        {"Tubular nylon (14 mm, 9/16 in)", K::Line, 0.016},
        {"Tubular nylon (25 mm, 1 in)", K::Line, 0.029},
    };
    switch (kind) {
    case K::Bulk: return bulk;
    case K::Surface: return surface;
    case K::Line: break;
    }
    return line;
}

bool materialKindOf(Quantity q, MaterialKind* kind)
{
    if (q == Quantity::Density)
        *kind = MaterialKind::Bulk;
    else if (q == Quantity::SurfaceDensity)
        *kind = MaterialKind::Surface;
    else if (q == Quantity::LinearDensity)
        *kind = MaterialKind::Line;
    else
        return false;
    return true;
}

std::string materialKey(const std::string& densityKey)
{
    static const std::string suffix = "density";
    if (densityKey.size() < suffix.size())
        return {};
    const size_t stem = densityKey.size() - suffix.size();
    if (densityKey.compare(stem, suffix.size(), suffix) != 0)
        return {};
    return densityKey.substr(0, stem) + "material";
}

const Material* findMaterial(MaterialKind kind, const std::string& name, const double* density)
{
    for (const Material& m : materials(kind))
        if (name == m.name && (!density || std::abs(*density - m.density) <= 1e-6 * m.density))
            return &m;
    return nullptr;
}

} // namespace loft
