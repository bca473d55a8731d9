// VecMat.h: the book's vector and matrix header (sec. 2.4, ch. 6). The types and functions of
// abinitio/VecMat.h, usable without the abinitio:: prefix as the book's code writes them.
#pragma once
#include "abinitio/VecMat.h"

using abinitio::int2;
using abinitio::int3;
using abinitio::int4;
using abinitio::mat3;
using abinitio::mat4;
using abinitio::vec2;
using abinitio::vec3;
using abinitio::vec4;

using abinitio::cross;
using abinitio::Degrees;
using abinitio::Determinant;
using abinitio::dot;
using abinitio::Frustum;
using abinitio::Inverse;
using abinitio::Invert;
using abinitio::InvertMatrix3x3;
using abinitio::InvertMatrix4x4;
using abinitio::length;
using abinitio::lerp;
using abinitio::LookAt;
using abinitio::LookTowards;
using abinitio::MatrixOrigin;
using abinitio::MatrixScale;
using abinitio::normalize;
using abinitio::NormalMatrix;
using abinitio::Orthographic;
using abinitio::Perspective;
using abinitio::Radians;
using abinitio::ReferenceFrame;
using abinitio::Rotate;
using abinitio::RotateAxis;
using abinitio::RotateX;
using abinitio::RotateY;
using abinitio::RotateZ;
using abinitio::Scale;
using abinitio::SetMatrixOrigin;
using abinitio::Translate;
using abinitio::Transpose;
using abinitio::Vec2;
using abinitio::Vec3;
using abinitio::Viewport;
