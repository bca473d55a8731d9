// ch02_clear_legacy.cpp — Clearing the Screen, version 1 (book section 2.2, figure 2-4)
// OpenGL 1: glColor and glBegin(GL_QUADS) fill the window green. Needs a compatibility-profile
// context, the only demo that does; Init says so clearly when the driver offers none.
// Keys and variants: see the registration below.
#include "abinitio/Demo.h"

using namespace abinitio;

namespace {

class ClearLegacy : public Demo {
public:
    bool Init() override {
        GLint mask = 0;
        glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
        if (!(mask & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT))
            return Fail("this driver gave no OpenGL compatibility profile, which glBegin/glEnd need");
        return true;
    }
    void Display(double) override {
        glColor3d(0, 1, 0);  // a vertex 'attribute' (green)
        glBegin(GL_QUADS);   // a square that covers the window
        glVertex2d(-1, -1);
        glVertex2d(-1, 1);
        glVertex2d(1, 1);
        glVertex2d(1, -1);
        glEnd();
        glFlush();
    }
};

ABINITIO_DEMO(ClearLegacy, {.id = "clear-legacy",
                            .chapter = 2,
                            .section = "2.2",
                            .title = "Clearing the screen, OpenGL 1 (glBegin/glEnd)",
                            .profile = Profile::Compatibility});

}  // namespace
