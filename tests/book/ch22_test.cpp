// Chapter 22 (animation) and the library Arcball of sec. 21.7: the book's printed calls, through its own
// headers and without a namespace, compile and do what the text says; the reader's class Frame and the
// Mesh class of 15.7 extended with transform, frameDown and children (22.2) compile beside them.
//   21.7  the library's Arcball as the book uses it: member m, Down(x, y), Drag(x, y), Up(), Draw(mat4)
//   22.2  class Frame { position, scale, orientation }; Frame(MatrixOrigin(m.transform),
//         MatrixScale(m.transform), Quaternion(m.transform)); arcball.MouseOverCenter(x, y),
//         arcball.MouseInSphere(x, y); mover.Down(&pickedMesh.frameDown.position, x, y, view, persp);
//         vec3 pDif = mover.Drag(x, y, modelview, persp); Quaternion qRot = arcball.Drag(x, y);
//         SetMatrixOrigin; TranslateTransform; RotateTransform with qq.SetMatrix(m->transform, scale),
//         qrot.GetMatrix(), Translate(*center)*rot*Translate(-*center)
//   Mended, where the printed code cannot compile: Frame's members made public and given the constructor
//   Down calls; Down's missing brace; frameDown.origin read as frameDown.position (the member Frame has);
//   RotateTransform(&pickedMesh, ...) for the Mesh * it takes; `&m - frameDown` as &m->frameDown;
//   arcball.Down(x, y, ...) as arcball.Down(x, y).
#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "Arcball.h"
#include "BookCanvas.h"
#include "Camera.h"
#include "Draw.h"
#include "GLXtras.h"
#include "Mesh.h"
#include "Quaternion.h"
#include "ReadersMesh.h"
#include "VecMat.h"
#include "Widgets.h"

void TranslateTransform(Mesh *m, vec3 pDif) {
    SetMatrixOrigin(m->transform, m->frameDown.position + pDif);
    for (int i = 0; i < (int)m->children.size(); i++) TranslateTransform(m->children[i], pDif);
}

void RotateTransform(Mesh *m, Quaternion qrot, vec3 *center) {
    // recursive, initial call with picked mesh and null center
    Quaternion qq = m->frameDown.orientation * qrot;
    qq.SetMatrix(m->transform, m->frameDown.scale);
    // apply qrot to m.transform rotation elements
    // if non-null, rotate m->base about center
    if (center) {
        // this is a child mesh: rotate origin of mesh around center
        mat4 rot = qrot.GetMatrix();
        mat4 x = Translate(*center) * rot * Translate(-*center);
        vec4 xo = x * vec4(m->frameDown.position, 1);
        SetMatrixOrigin(m->transform, vec3(xo.x, xo.y, xo.z));
    }
    vec3 *c = center ? center : &m->frameDown.position;
    for (int i = 0; i < (int)m->children.size(); i++) RotateTransform(m->children[i], qrot, c);
    // rotate descendant child about selected mesh origin
}

namespace {

// True when the library's Mover has the book's forms without a viewport (sec. 11.2, chapter 11's part).
template <class M>
constexpr bool kBookMoverForms = requires(M m, vec3 p, mat4 v) {
    m.Down(&p, 0.f, 0.f, v, v);
    { m.Drag(0.f, 0.f, v, v) } -> std::convertible_to<vec3>;
};

// Until then, the same calls on the viewport-taking forms, with the translation since mouse-down that
// sec. 22.2 says Drag returns.
struct MoverOnViewport : abinitio::Mover {
    vec3 down;
    void Down(vec3 *p, float x, float y, mat4 modelview, mat4 persp) {
        abinitio::Mover::Down(p, x, y, modelview, persp, 200, 200);
        down = *p;
    }
    vec3 Drag(float x, float y, mat4 modelview, mat4 persp) {
        abinitio::Mover::Drag(x, y, modelview, persp, 200, 200);
        return Point() - down;
    }
};
using BookMover = std::conditional_t<kBookMoverForms<Mover>, Mover, MoverOnViewport>;

// Sec. 22.2's application: meshes, the picked mesh, and the two widgets.
struct Articulation {
    std::vector<Mesh> meshes;
    int nmeshes = 0;
    Mesh &pickedMesh;
    BookMover mover;
    Arcball arcball;
    bool moverPicked = false, arcballPicked = false;
    explicit Articulation(int n) : meshes(n), nmeshes(n), pickedMesh(meshes[0]) {}

    void Down(int x, int y, mat4 view, mat4 persp) {
        moverPicked = arcball.MouseOverCenter(x, y);
        arcballPicked = !moverPicked && arcball.MouseInSphere(x, y);
        // store frames for all meshes
        for (int i = 0; i < nmeshes; i++) {
            Mesh &m = meshes[i];
            m.frameDown = Frame(MatrixOrigin(m.transform), MatrixScale(m.transform), Quaternion(m.transform));
        }
        // set widget
        if (moverPicked) mover.Down(&pickedMesh.frameDown.position, x, y, view, persp);
        if (arcballPicked) arcball.Down(x, y);
    }

    void Drag(int x, int y, mat4 modelview, mat4 persp) {
        if (moverPicked) {
            vec3 pDif = mover.Drag(x, y, modelview, persp);
            SetMatrixOrigin(pickedMesh.transform, pickedMesh.frameDown.position);
            // Mover updates pickedMesh.position but not child positions
            for (int i = 0; i < (int)pickedMesh.children.size(); i++)
                TranslateTransform(pickedMesh.children[i], pDif);
            // apply translation to children only (see below)
        } else {
            Quaternion qRot = arcball.Drag(x, y);
            RotateTransform(&pickedMesh, qRot, NULL);
            // rotate selected mesh and child meshes (see below)
        }
    }
};

// A parent at the origin with a child half a unit to its right, seen from 5 units away.
struct Scene {
    Articulation app{2};
    mat4 modelview = Translate(0, 0, -5), persp = Perspective(30, 1, .1f, 100);
    Scene() {
        app.meshes[1].transform = Translate(.5f, 0, 0);
        app.meshes[0].children.push_back(&app.meshes[1]);
        app.arcball.center = vec2(100, 100);  // over the parent's origin on a 200 x 200 screen
        app.arcball.radius = 60;
    }
};

// Sec. 21.7: the library's Arcball in the book's form: m, Down(x, y), Drag, Up.
TEST(BookCh22, LibraryArcballAsPrinted) {
    mat4 modelview = Translate(0, 0, -5);
    Arcball arcball;
    arcball.center = vec2(100, 100);
    arcball.radius = 80;
    arcball.m = &modelview;
    EXPECT_TRUE(arcball.MouseInSphere(150, 100));
    EXPECT_FALSE(arcball.MouseInSphere(190, 100));
    EXPECT_TRUE(arcball.MouseOverCenter(103, 98));
    EXPECT_FALSE(arcball.MouseOverCenter(130, 100));
    arcball.Down(100, 100);
    Quaternion qRot = arcball.Drag(140, 100);  // half the radius right: 30 degrees on the sphere
    vec3 front = normalize(Vec3(modelview * vec4(0, 0, 1, 0)));
    EXPECT_NEAR(Degrees(std::acos(front.z)), 30, .1f);
    EXPECT_GT(front.x, 0) << "the front follows the mouse to the right";
    EXPECT_NEAR(MatrixOrigin(modelview).z, -5, 1e-6) << "translation kept";
    vec4 q = qRot.GetMatrix() * vec4(0, 0, 1, 0);
    EXPECT_NEAR(q.x, front.x, 1e-5) << "the quaternion is the drag's rotation";
    arcball.Up();
    EXPECT_EQ(length(arcball.mouseDown - arcball.mouseMove), 0);
}

// Sec. 21.7: the library's Arcball::Draw: the circle, and the arc while dragging.
TEST(BookCh22, LibraryArcballDraw) {
    BOOK_CANVAS(canvas, 200, 200);
    mat4 modelview;
    Arcball arcball;
    arcball.center = vec2(100, 100);
    arcball.radius = 80;
    arcball.m = &modelview;
    arcball.Down(100, 60);
    arcball.Drag(160, 60);
    arcball.Draw(mat4());
    abinitio::Image image = canvas.Read();
    auto red = [](bookcanvas::Rgb p) { return p.r > 150 && p.g < 50; };
    EXPECT_GT(bookcanvas::CountNear(image, 180, 100, 2, red), 0) << "the circle";
    EXPECT_GT(bookcanvas::CountNear(image, 20, 100, 2, red), 0);
    vec3 v1 = arcball.BallV(vec2(100, 60)), v2 = arcball.BallV(vec2(160, 60)), mid = normalize(v1 + v2);
    EXPECT_GT(bookcanvas::CountNear(image, 100 + 80 * mid.x, 100 + 80 * mid.y, 2, red), 0) << "the arc";
    EXPECT_EQ(bookcanvas::CountNear(image, 100, 100, 10, red), 0);
    EXPECT_EQ(PrintGLErrors(), 0);
}

// Sec. 22.2: on the arcball's centre the Mover translates the picked mesh, and its child with it.
TEST(BookCh22, ArticulationTranslate) {
    BOOK_CANVAS(canvas, 200, 200);  // the book's Mover forms read the viewport
    Scene scene;
    Articulation &app = scene.app;
    // Horizontal drags along the middle row, where y up and y down name the same pixels.
    app.Down(100, 100, scene.modelview, scene.persp);
    EXPECT_TRUE(app.moverPicked);
    EXPECT_FALSE(app.arcballPicked);
    app.Drag(130, 100, scene.modelview, scene.persp);
    app.Drag(150, 100, scene.modelview, scene.persp);  // a second step: pDif is from mouse-down
    vec3 parent = MatrixOrigin(app.meshes[0].transform), child = MatrixOrigin(app.meshes[1].transform);
    vec2 s = ScreenPoint(parent, scene.persp * scene.modelview, 200, 200);
    EXPECT_NEAR(s.x, 150, 1) << "the parent under the mouse";
    EXPECT_NEAR(parent.y, 0, 1e-4);
    EXPECT_GT(parent.x, .3f);
    EXPECT_NEAR(child.x - parent.x, .5f, 1e-4) << "the child moved as far as its parent";
    EXPECT_NEAR(child.y, 0, 1e-4);
}

// Sec. 22.2: inside the sphere the Arcball's quaternion turns the picked mesh and carries its child round.
TEST(BookCh22, ArticulationRotate) {
    Scene scene;
    Articulation &app = scene.app;
    app.Down(100, 100 + 20, scene.modelview, scene.persp);  // off the centre, inside the sphere
    EXPECT_FALSE(app.moverPicked);
    EXPECT_TRUE(app.arcballPicked);
    app.Drag(100 + 30, 100 + 20, scene.modelview, scene.persp);
    vec3 axis(0, 0, 1);
    vec3 front = normalize(Vec3(app.meshes[0].transform * vec4(axis, 0)));
    EXPECT_GT(front.x, .1f) << "the parent turned toward the drag";
    // The child's origin turned about the parent's origin by the same rotation, its distance kept.
    vec3 child = MatrixOrigin(app.meshes[1].transform);
    vec3 expected = Vec3(app.meshes[0].transform * vec4(.5f, 0, 0, 0));
    EXPECT_NEAR(length(child - expected), 0, 1e-4);
    EXPECT_NEAR(length(child), .5f, 1e-4);
    // The child's orientation is the parent's (both started unrotated).
    mat4 pr = app.meshes[0].transform, cr = app.meshes[1].transform;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) EXPECT_NEAR(pr[i][j], cr[i][j], 1e-5);
}

}  // namespace
