// Named scenes for image-baseline tests. Each test file registers the scenes it can
// render; tests/widgets/image_check.cpp renders one by name at a fixed size and DPI and
// compares it with tests/baselines/<test>.png (see cmake/VerstakImageTest.cmake).
#pragma once

#include <QImage>
#include <QSize>

#include <functional>
#include <map>
#include <string>

using ImageSceneRenderer = std::function<QImage(QSize size, double devicePixelRatio)>;

std::map<std::string, ImageSceneRenderer>& imageScenes();

struct ImageSceneRegistrar
{
    ImageSceneRegistrar(const char* name, ImageSceneRenderer renderer) { imageScenes()[name] = std::move(renderer); }
};
