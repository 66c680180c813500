#pragma once
// The component tree <-> XML, generic over component types: each component is an element named
// typeKey(type) (model/Component.h) with attributes name="..." and, when set, the material name
// of each density property: material="..." for "density", line_material="..." for a parachute's
// "line_density" (the rule: the key with "density" replaced by "material");
// inside it, first its properties (io/LoftProperties.h, all of them, in spec order), then the
// type's extra data (rocket: <designer>, <comment>; a stage's and a pod or booster set's own
// <motor> and its entries for named motor configurations, io/LoftConfigurations.h; free-form
// fins: <points>), then its child
// components directly, in order. Reading accepts properties, extras and children in any order;
// child order is kept.
//
// Reading errors (InputError naming file, line, field "<component name>/<key>"): any invalid
// property value; a component type that cannot be placed in its parent (Component::
// canHaveChild); invalid free-form fin points (fewer than 3, negative y, ends off the root, no
// span or area); a tube wall thicker than the tube's outer radius (body tube, inner tube, launch
// lug); a centering ring whose inner radius is not smaller than its given outer radius.
// Warnings: unknown elements and attributes (ignored), a property given twice (the last wins),
// stray text.
#include "io/LoftXmlContext.h"
#include "model/Component.h"

#include <pugixml.hpp>

#include <memory>

namespace loft {

void writeLoftComponent(pugi::xml_node parent, const Component& c);

// Reads `elem`, which must be named typeKey(type), and its subtree.
std::unique_ptr<Component> readLoftComponent(const LoftXmlContext& ctx, const pugi::xml_node& elem,
                                             ComponentType type);

} // namespace loft
