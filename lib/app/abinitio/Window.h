// Window.h: the windowed app (GLFW). It owns the loop: PageUp/PageDown or the arrow keys step
// through the demos, Tab through a demo's variants, F12 saves a screenshot, H prints help, Esc quits.
#pragma once
#include <string>
#include <vector>

#include "abinitio/Demo.h"
#include "abinitio/Events.h"

namespace abinitio {

struct WindowOptions {
    std::string id;  // demo to start with ("" for the first)
    std::string variant;
    int width = 800, height = 800;  // window size in screen coordinates
    int frames = 0;                 // stop after this many frames (0: run until closed)
    double fixedTime = -1;          // pin the demo clock (>= 0), e.g. to compare with a headless render
    double seconds = 0;             // stop after this many seconds (0: run until closed), printing
                                    // "frames: N in T s"; the window loop is the interactive one
    std::string screenshot;         // with frames or seconds: write the last frame to this PNG
    std::vector<Event> events;
    const DemoInfo *info = nullptr;  // run this one demo (outside the registry) instead of the registry's
                                     // scripted input, one due event before each frame (app keys work too)
};

// The keys the window handles itself for every demo (Tab, which steps through variants, is listed
// with the variants): one line of the help text, so that no demo's registered keys repeat them.
extern const char *const kAppKeys;

// The help shown by H and printed when a demo starts: id, title and section, the registered keys and
// variants, then kAppKeys; all of it from the registration.
std::string HelpText(const DemoInfo &info);

// True when a window can be opened (a display is reachable).
bool DisplayAvailable();

// Runs demos in a window; returns a process exit code (0 ok, 1 failure) after printing why.
int RunWindow(const WindowOptions &options);

}  // namespace abinitio
