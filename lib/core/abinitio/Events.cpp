#include "abinitio/Events.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "abinitio/FileCheck.h"

namespace abinitio {

int KeyFromName(const std::string &name) {
    if (name.size() == 1) {
        char c = char(std::toupper(static_cast<unsigned char>(name[0])));
        if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) return c;  // ASCII, as GLFW
        if (c == '=' || c == '-' || c == ',' || c == '.' || c == '/' || c == '[' || c == ']') return c;
    }
    static const std::map<std::string, int> named = {
        {"space", Key::Space},         {"tab", Key::Tab},      {"enter", Key::Enter},
        {"escape", Key::Escape},       {"up", Key::Up},        {"down", Key::Down},
        {"left", Key::Left},           {"right", Key::Right},  {"pageup", Key::PageUp},
        {"pagedown", Key::PageDown},   {"home", Key::Home},    {"end", Key::End},
        {"backspace", Key::Backspace}, {"delete", Key::Delete}};
    std::string lower = name;
    for (char &c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (lower.size() >= 2 && lower[0] == 'f' && std::isdigit(static_cast<unsigned char>(lower[1]))) {
        int n = std::atoi(lower.c_str() + 1);
        if (n >= 1 && n <= 12) return Key::F1 + n - 1;
    }
    auto it = named.find(lower);
    return it == named.end() ? -1 : it->second;
}

// Applies one trailing word (a modifier or a button name); false if the word means nothing.
static bool ApplyWord(const std::string &word, Event &e) {
    if (word == "shift")
        e.mods |= ModShift;
    else if (word == "ctrl" || word == "control")
        e.mods |= ModControl;
    else if (word == "alt")
        e.mods |= ModAlt;
    else if (word == "left")
        e.button = MouseLeft;
    else if (word == "right")
        e.button = MouseRight;
    else if (word == "middle")
        e.button = MouseMiddle;
    else
        return false;
    return true;
}

// Parses one non-empty statement; false with a reason in *why.
static bool ParseStatement(const std::string &statement, Event &e, std::string *why) {
    std::istringstream in(statement);
    std::string action;
    if (!(in >> e.time) || e.time < 0) return *why = "expected a time in seconds (>= 0) first", false;
    if (!(in >> action)) return *why = "expected an action after the time", false;
    if (action == "down" || action == "move" || action == "up") {
        e.type = action == "down" ? EventType::Down : action == "move" ? EventType::Move : EventType::Up;
        if (!(in >> e.x >> e.y)) return *why = "'" + action + "' needs X Y pixel coordinates", false;
    } else if (action == "wheel") {
        e.type = EventType::Wheel;
        if (!(in >> e.spin)) return *why = "'wheel' needs a number (positive: away from the user)", false;
    } else if (action == "key") {
        e.type = EventType::Key;
        std::string name;
        if (!(in >> name)) return *why = "'key' needs a key name", false;
        if ((e.key = KeyFromName(name)) < 0) return *why = "unknown key name '" + name + "'", false;
    } else {
        return *why = "unknown action '" + action + "' (down, move, up, wheel, key)", false;
    }
    for (std::string word; in >> word;)
        if (!ApplyWord(word, e)) return *why = "unexpected word '" + word + "'", false;
    return true;
}

bool ParseEvents(const std::string &text, std::vector<Event> &events, std::string *error) {
    events.clear();
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); number++) {
        line = line.substr(0, line.find('#'));
        std::istringstream statements(line);
        for (std::string statement; std::getline(statements, statement, ';');) {
            if (statement.find_first_not_of(" \t\r") == std::string::npos) continue;
            Event e;
            std::string why;
            if (!ParseStatement(statement, e, &why)) {
                if (error) *error = "line " + std::to_string(number) + ": " + why;
                return false;
            }
            if (events.size() >= kMaxEvents) {
                if (error)
                    *error = "line " + std::to_string(number) + ": more than " + std::to_string(kMaxEvents) +
                             " events; split the script";
                return false;
            }
            events.push_back(e);
        }
    }
    std::stable_sort(events.begin(), events.end(),
                     [](const Event &a, const Event &b) { return a.time < b.time; });
    return true;
}

bool LoadEvents(const std::string &fileOrScript, std::vector<Event> &events, std::string *error) {
    // Anything that exists by this name is the file meant, and must be a regular one of bounded size:
    // a folder is not an empty script, and a FIFO or /dev/zero must not block or read without end.
    struct stat st;
    if (stat(fileOrScript.c_str(), &st) == 0) {
        std::string text, why;
        if (!ReadTextFile(fileOrScript, text, &why, kMaxEventsFileBytes)) {
            if (error) *error = "events file " + why;
            return false;
        }
        if (ParseEvents(text, events, &why)) return true;
        if (error) *error = fileOrScript + ": " + why;
        return false;
    }
    if (fileOrScript.find(' ') == std::string::npos) {
        if (error) *error = "cannot open events file " + fileOrScript;
        return false;
    }
    std::string why;
    if (ParseEvents(fileOrScript, events, &why)) return true;
    if (error) *error = "events script: " + why;
    return false;
}

void CursorToFramebuffer(double cursorX, double cursorY, int windowWidth, int windowHeight, int fbWidth,
                         int fbHeight, float &x, float &y) {
    double sx = windowWidth > 0 ? double(fbWidth) / windowWidth : 1;
    double sy = windowHeight > 0 ? double(fbHeight) / windowHeight : 1;
    x = float(cursorX * sx);
    y = float((windowHeight - cursorY) * sy);
}

}  // namespace abinitio
