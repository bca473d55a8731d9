// Events.h: input events for demos, the scripts that drive them headless, and cursor mapping.
#pragma once
#include <string>
#include <vector>

namespace abinitio {

// Modifier bits, the same values as GLFW's GLFW_MOD_*.
enum Modifier { ModShift = 1, ModControl = 2, ModAlt = 4 };

// Mouse buttons, the same values as GLFW's GLFW_MOUSE_BUTTON_*.
enum MouseButtonId { MouseLeft = 0, MouseRight = 1, MouseMiddle = 2 };

// Key codes for Demo::Key and the events script: letters and digits are their upper-case ASCII,
// punctuation its ASCII ('=', '-', ...), and the others these (GLFW's values, so the window passes
// GLFW's codes through; Window.cpp checks that they agree). A namespace, not an enum class, so
// `key == Key::Up` compares with an int.
namespace Key {
enum : int {
    Space = 32,
    Escape = 256,
    Enter = 257,
    Tab = 258,
    Backspace = 259,
    Delete = 261,
    Right = 262,
    Left = 263,
    Down = 264,
    Up = 265,
    PageUp = 266,
    PageDown = 267,
    Home = 268,
    End = 269,
    F1 = 290,  // F1..F12 are consecutive
    F12 = 301,
    KeypadSubtract = 333,
    KeypadAdd = 334,
    LeftShift = 340,
    LeftControl = 341,
    RightShift = 344,
    RightControl = 345,
};
}  // namespace Key

enum class EventType { Down, Move, Up, Wheel, Key };

// One scripted input event; x, y are framebuffer pixels with the origin at the lower left.
struct Event {
    double time = 0;
    EventType type = EventType::Key;
    float x = 0, y = 0;
    float spin = 0;  // wheel
    int key = 0;     // a Key code
    int button = MouseLeft;
    int mods = 0;
};

// Parses an events script: one event per line (or separated by ';'), '#' starts a comment:
//   TIME down X Y [left|right|middle] [shift] [ctrl] [alt]
//   TIME move X Y [mods]      TIME up X Y [button] [mods]
//   TIME wheel SPIN [mods]    TIME key NAME [mods]   (NAME: A-Z, 0-9, F1-F12, Space, Tab, Enter,
//                                                     Escape, Up, Down, Left, Right, PageUp, PageDown)
// Events come back sorted by time; on a malformed line returns false with the line number in *error.
bool ParseEvents(const std::string &text, std::vector<Event> &events, std::string *error);

// Reads a script file, or, when the argument is not a file but contains a space, parses it inline.
bool LoadEvents(const std::string &fileOrScript, std::vector<Event> &events, std::string *error);

// The Key code for a key name as the script writes it, or -1 if unknown.
int KeyFromName(const std::string &name);

// Maps a cursor position (window coordinates, y down) to framebuffer pixels with y up, so the
// same numbers work at any content scale (HiDPI: framebuffer larger than the window).
void CursorToFramebuffer(double cursorX, double cursorY, int windowWidth, int windowHeight, int fbWidth,
                         int fbHeight, float &x, float &y);

}  // namespace abinitio
