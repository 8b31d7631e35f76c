// GLX's view of the configurations (platform/x11/configs.h): GLX 1.4 table
// 3.1's attributes, glXChooseFBConfig's matching and sort (§3.3.3) and
// glXChooseVisual's choice (§3.4).
#pragma once

#include <vector>

#include "platform/x11/configs.h"

namespace utahgl::glx {

using x11::FBConfig;

// Table 3.1's value of `attribute`; false for attributes GLX does not define.
bool attribute(const FBConfig& c, int attribute, int& value);

// glXChooseFBConfig (§3.3.3): those matching the GLX 1.3 attribute list,
// sorted by table 3.4's rules; false for an attribute GLX does not define.
bool choose_configs(const std::vector<FBConfig>& all, const int* attribs,
                    std::vector<const FBConfig*>& out);

// glXChooseVisual (§3.4): the best for a GLX 1.2 list, nullptr when none matches.
const FBConfig* choose_visual_config(const std::vector<FBConfig>& all, const int* attribs);

}  // namespace utahgl::glx
