// Chapter 6 (2D and 3D transformations): the book's printed calls, through its own headers and
// without a namespace, compile and do what the text says.
#include <gtest/gtest.h>

#include "GLXtras.h"
#include "VecMat.h"

namespace {

// Sec. 6.3: matrices compose right to left; rotate first, then translate.
TEST(BookCh06, TranslateAfterRotate) {
    vec4 p(1, 0, 0, 1);
    vec4 xp = Translate(-1, -1, 0) * RotateZ(90) * p;
    EXPECT_NEAR(xp.x, -1, 1e-5);
    EXPECT_NEAR(xp.y, 0, 1e-5);
}

}  // namespace
