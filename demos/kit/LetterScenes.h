// LetterScenes.h: how large the letter demos of chapters 4-6 draw the letter (kit/Letter.h) in
// the +/-1 window, in one place, so their probes compare the pictures with the letter they draw.
#pragma once

namespace abinitio::kit::letter_scenes {

// letter (secs 4.4-4.5): SetUnitSize to .9, a margin inside the window.
constexpr float kLetterUnitSize = .9f;
// rotate-letter (ch. 5): its farthest corner from the centre stays inside the window as it turns.
constexpr float kRotateLetterUnitSize = .7f;
// rotate-letter-3d (ch. 6): small enough to stay in view as it turns.
constexpr float kRotateLetter3DUnitSize = .7f;

}  // namespace abinitio::kit::letter_scenes
