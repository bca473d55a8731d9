// Chapter 8 (camera and scene): the book's printed library calls, through its own headers and
// without a namespace, compile and do what the text says.
// Sections: 8.2 "Camera Stabilization" (arcball.Rotation, Inverse, normalize, cross, RotateZ), 8.3
// the Camera declaration, camera.fullview*Scale, camera.MouseDown/MouseDrag/MouseUp given cursor
// positions (y down, "the y-inversion ... is (by default) performed by the Camera class").
#include <gtest/gtest.h>

#include <cmath>

#include "Arcball.h"
#include "Camera.h"
#include "GLXtras.h"
#include "VecMat.h"

namespace {

// Sec. 8.3: the declaration, and the view with the cube's scale.
TEST(BookCh08, CameraDeclaration) {
    int winWidth = 500, winHeight = 500;
    Camera camera(winWidth / 2, winHeight, vec3(0, 0, 0), vec3(0, 0, -1), 30);
    float cubeSize = .05f, cubeStretch = cubeSize;
    mat4 m = camera.fullview * Scale(cubeSize, cubeSize, cubeStretch);
    vec4 centre = m * vec4(0, 0, 0, 1);
    EXPECT_NEAR(centre.x / centre.w, 0, 1e-5) << "no initial rotation: the cube is straight ahead";
    EXPECT_NEAR(camera.modelview[2][3], -1, 1e-5) << "an initial translation by -1 in Z";
    EXPECT_NEAR(camera.persp[1][1] / camera.persp[0][0], .5f, 1e-5) << "aspect ratio 250/500";
    EXPECT_NEAR(camera.persp[1][1], 1 / std::tan(Radians(15)), 1e-4) << "a 30 degree field of view";
}

// The cube's top (0, 1, 0) as the camera sees it, in eye space.
vec3 Top(const Camera &camera) { return vec3(camera.modelview * vec4(0, 1, 0, 0)); }

// Sec. 8.3 with 6.6 "Ups and Downs": the callbacks pass glfwGetCursorPos positions (y grows
// downward); dragging down the window tips the cube's top toward the viewer, as a y-up drag down
// does with the framework's form.
TEST(BookCh08, MouseDragDownTipsTheTopTowardTheViewer) {
    int winWidth = 500, winHeight = 500;
    Camera camera(winWidth / 2, winHeight, vec3(0, 0, 0), vec3(0, 0, -1), 30);
    double x = 125, y = 200;  // cursor: 50 above the middle of the 250 x 500 half
    camera.MouseDown(x, y);
    y += 100;  // down the window
    camera.MouseDrag(x, y);
    camera.MouseUp();
    EXPECT_GT(Top(camera).z, .2f) << "top toward the viewer (+z in eye space)";
    EXPECT_NEAR(Top(camera).x, 0, 1e-4f) << "a vertical drag turns only about x";
    // The framework's camera given the same drag in y-up pixels.
    abinitio::Camera framework(winWidth / 2, winHeight, vec3(0, 0, 0), vec3(0, 0, -1), 30);
    framework.MouseDown(125, 300);
    framework.MouseDrag(125, 200);
    framework.MouseUp();
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) EXPECT_NEAR(camera.modelview[i][j], framework.modelview[i][j], 1e-5f);
}

// At a content scale of 2 the cursor (window units) and the framebuffer differ by 2; the book sizes
// the camera in the cursor's units (winWidth, winHeight), so the same hand motion turns it as far
// as the framework's camera sized to the framebuffer and given framebuffer pixels.
TEST(BookCh08, SameTurnAtContentScale2) {
    int winWidth = 500, winHeight = 500;  // window; the framebuffer is 1000 x 1000
    Camera camera(winWidth / 2, winHeight, vec3(0, 0, 0), vec3(0, 0, -1), 30);
    abinitio::Camera framework(2 * winWidth / 2, 2 * winHeight, vec3(0, 0, 0), vec3(0, 0, -1), 30);
    double x0 = 100, y0 = 180, x1 = 170, y1 = 260;  // cursor drag
    camera.MouseDown(x0, y0);
    camera.MouseDrag(x1, y1);
    framework.MouseDown(float(2 * x0), float(2 * (winHeight - y0)));
    framework.MouseDrag(float(2 * x1), float(2 * (winHeight - y1)));
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) EXPECT_NEAR(camera.modelview[i][j], framework.modelview[i][j], 1e-5f);
    EXPECT_LT(camera.modelview[0][0], .999f) << "the drag turned the view";
}

// Sec. 8.2: "SetRotateCenter; when passed a 3D point, all future rotations will occur about it":
// the point stays where it is on the screen while the view turns about it.
TEST(BookCh08, SetRotateCenter) {
    Camera camera(400, 400, vec3(0, 0, 0), vec3(0, 0, -5));
    vec3 p(1, .5f, 0);
    camera.SetRotateCenter(p);
    vec4 before = camera.modelview * vec4(p, 1);
    camera.MouseDown(200.0, 200.0);
    camera.MouseDrag(260.0, 150.0);
    camera.MouseUp();
    vec4 after = camera.modelview * vec4(p, 1);
    for (int i = 0; i < 3; i++) EXPECT_NEAR(after[i], before[i], 1e-4f);
    EXPECT_LT(camera.modelview[0][0], .99f) << "and the view did turn";
}

// Sec. 8.2 "Camera Stabilization": the corrective roll levels the horizon, as printed (the
// printed zrot is then used as zRot: a reference bridges the book's two spellings).
TEST(BookCh08, StabilizationLevelsTheHorizon) {
    Camera camera(400, 400, vec3(0, 0, 0), vec3(0, 0, -5));
    Arcball &arcball = camera.arcball;
    arcball.Down(200, 200, RotateZ(20) * RotateX(30) * RotateY(40));  // a tilted horizon
    vec3 tran(0, 0, -5);
    mat4 modelview;
    // compute camera axes in world space
    mat4 r = arcball.Rotation(), inv = Inverse(r);
    vec3 xCam = normalize(vec3(inv[0][0], inv[1][0], inv[2][0]));
    vec3 zCam = normalize(vec3(inv[0][2], inv[1][2], inv[2][2]));
    // camera XY-plane normal is zCam, world XZ-plane normal is Y-axis
    vec3 v = normalize(cross(vec3(0, 1, 0), zCam));  // v is xCam rotated to world XZ-plane
    float c = dot(v, xCam);                          // cosine angle of rotation
    c = c < -1 ? -1 : c > 1 ? 1 : c;                 // unit vecs can exceed 1
    float rad = -acos(c);                            // angle in radians
    vec3 zz = cross(xCam, v);                        // test rotation direction
    if (dot(zz, zCam) < 0) rad = -rad;
    mat4 zrot = RotateZ(rad * 180 / 3.14159f);  // corrective roll
    mat4 &zRot = zrot;
    modelview = Translate(tran) * zRot * r;  // horizon now level
    // Level: the camera's x axis, seen in world space, has no y.
    vec3 xWorld = vec3(Inverse(modelview) * vec4(1, 0, 0, 0));
    EXPECT_NEAR(xWorld.y, 0, 1e-3f);
    EXPECT_GT(std::fabs(rad), .05f) << "the horizon was tilted before";
}

}  // namespace
