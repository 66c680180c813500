#pragma once
// The materials a part can be made of, as OpenRocket's three kinds: bulk materials (kg/m^3:
// tubes, nose cones, fins, rings), surface materials (kg/m^2: parachute canopies, streamers) and
// line materials (kg/m: shroud lines, shock cords). A part stores its material's name
// (Component::materialName) and density (its "density" property), a parachute its shroud lines'
// the same way (its "line_density" property and that property's material name); a density that
// is no listed material's is a custom material.
//
// The figures are those of OpenRocket's built-in material database (OpenRocket 24.12,
// info.openrocket.core.database.Databases, which gives MatWeb data sheets and Peak of Flight
// issue 615 as its sources), typed in from that list, names as OpenRocket spells them so that
// an .ork's material is recognised by name.
#include "model/Quantity.h"

#include <string>
#include <vector>

namespace loft {

enum class MaterialKind { Bulk, Surface, Line };

struct Material {
    const char* name;
    MaterialKind kind;
    double density;  // kg/m^3, kg/m^2 or kg/m by kind
};

// Every listed material of one kind, in the order shown to the user.
const std::vector<Material>& materials(MaterialKind kind);

// The kind a density of this quantity is: Density -> Bulk, SurfaceDensity -> Surface,
// LinearDensity -> Line; false for other quantities.
bool materialKindOf(Quantity densityQuantity, MaterialKind* kind);

// The name under which a density property's material name is written and shown: its key with
// "density" replaced by "material" ("density" -> "material", "line_density" -> "line_material");
// "" for a key that does not end in "density".
std::string materialKey(const std::string& densityKey);

// The listed material of that kind with this name (exact) and, when `density` is given, this
// density (relative 1e-6); nullptr if none.
const Material* findMaterial(MaterialKind kind, const std::string& name, const double* density = nullptr);

} // namespace loft
