#pragma once
// The first component named `name` in `root`'s subtree (root included, in visit order), or
// nullptr: how a test picks a part of a design it read by the name the file gives it.
#include "model/Component.h"

#include <string>

namespace loft::test {

inline const Component* componentNamed(const Component& root, const std::string& name)
{
    const Component* found = nullptr;
    root.visit([&](const Component& c) {
        if (!found && c.name() == name)
            found = &c;
    });
    return found;
}

} // namespace loft::test
