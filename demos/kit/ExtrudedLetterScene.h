// ExtrudedLetterScene.h: extruded-letter's starting view (bonus 2 of exercise 7.6) and drag rate
// in one place, so its probes can undo the start rotation with a drag.
#pragma once
#include "abinitio/VecMat.h"

namespace abinitio::kit::extruded_letter_scene {

// Degrees about the Y axis (.x) and the X axis (.y).
inline const vec2 kStartRotation(-35, 20);
inline const vec3 kStartTranslation(0, 0, -6);
constexpr float kRotSpeed = .3f;  // degrees of rotation per pixel dragged

}  // namespace abinitio::kit::extruded_letter_scene
