#include "abinitio/CameraControl.h"

#include "abinitio/Events.h"

namespace abinitio {

void CameraButton(Camera &camera, float x, float y, int button, bool down, int mods) {
    if (down)
        camera.MouseDown(x, y, mods & ModShift, mods & ModControl, button == MouseRight);
    else
        camera.MouseUp();
}

void CameraMove(Camera &camera, float x, float y, int mods) {
    if (camera.down) camera.MouseDrag(x, y, mods & ModShift);
}

void CameraWheel(Camera &camera, float spin, int mods) { camera.MouseWheel(spin, mods & ModShift); }

void MoverOrCameraButton(Mover &mover, Camera &camera, vec3 *picked, float x, float y, int button, bool down,
                         int mods, int width, int height) {
    if (!down) {
        mover.Up();
        camera.MouseUp();
    } else if (picked && button == MouseLeft) {
        mover.Down(picked, x, y, camera.modelview, camera.persp, width, height);
    } else {
        mover.Unset();
        CameraButton(camera, x, y, button, down, mods);
    }
}

bool MoverOrCameraMove(Mover &mover, Camera &camera, float x, float y, int mods, int width, int height) {
    if (!mover.IsDragging()) {
        CameraMove(camera, x, y, mods);
        return false;
    }
    mover.Drag(x, y, camera.modelview, camera.persp, width, height);
    return true;
}

void MoverOrCameraWheel(Mover &mover, Camera &camera, float spin, int mods) {
    if (mover.IsSet())
        mover.Wheel(spin, camera.modelview);
    else
        CameraWheel(camera, spin, mods);
}

}  // namespace abinitio
