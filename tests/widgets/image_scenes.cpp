// SPDX-License-Identifier: GPL-3.0-or-later
#include "image_scenes.h"

// A function-local static: scenes register from other files' static initialisers, whose
// order relative to a namespace-scope map would be unspecified.
std::map<std::string, ImageSceneRenderer>& imageScenes()
{
    static std::map<std::string, ImageSceneRenderer> scenes;
    return scenes;
}
