// DemoRunner.h: drives one demo for either app (window or headless): creation, variants, the
// clock the demo sees, resizes (zero sizes are held back), events, and app-wide keys.
#pragma once
#include <memory>
#include <string>

#include "abinitio/ContextResources.h"  // DefaultFramebuffer
#include "abinitio/Demo.h"

namespace abinitio {

class DemoRunner {
public:
    // Creates the demo, selects the variant and calls Init and Resize; false with *error on failure.
    bool Start(const DemoInfo &info, const std::string &variant, int width, int height, std::string *error);
    // Destroys the demo (its GL objects go with it; the context must still be current).
    void Stop();
    // A new framebuffer size; a zero size (minimised window) is ignored.
    void Resize(int width, int height);
    // Sets the viewport to the whole framebuffer and calls Display at time.
    void Display(double time);
    // Delivers an event at its time; Tab / shift-Tab step through variants.
    void Dispatch(const Event &e);
    // Selects a variant by name ("" for the default); false if the demo has no such variant.
    bool SetVariant(const std::string &name);
    // Steps to the next (+1) or previous (-1) variant, the default counting as one.
    void StepVariant(int direction);

    // True when the demo's picture changes with time now, so a window must keep drawing.
    bool Animating() const { return current && information->animates && current->Animating(); }

    Demo *demo() const { return current.get(); }
    const DemoInfo *info() const { return information; }
    // "id" or "id:variant", for titles and file names.
    std::string Name() const;

private:
    std::unique_ptr<Demo> current;
    const DemoInfo *information = nullptr;
};

}  // namespace abinitio
