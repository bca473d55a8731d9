// Bezier.h: the book's Bezier curve and patch functions (ch. 16, 18): BezierPoint, SetCoeffs,
// PointFromCtrlPts, PointFromCoeffs and BezierPatch(ctrlPts, s, t, &p, &n); without the abinitio:: prefix.
// The book has the reader write class Bezier (sec. 16.8, 17.4) and the free functions SetCoeffs(),
// PointFromCtrlPts(s, t), PointFromCoeffs(s, t) and BezierPatch(s, t, &p, &n) on a global ctrlPt array
// (sec. 18.6-18.7); so the library's classes stay abinitio::Bezier and abinitio::BezierPatch (the
// latter would clash with the reader's function), and the library's functions here take the control
// points as their first argument, which makes them overloads of the reader's, not rivals.
#pragma once
#include "VecMat.h"
#include "abinitio/Bezier.h"
#include "abinitio/BezierPatch.h"

using abinitio::BezierPoint;
using abinitio::BezierTangent;
using abinitio::CoonsPatch;
using abinitio::PointFromCoeffs;
using abinitio::PointFromCtrlPts;
using abinitio::SetCoeffs;
using abinitio::book::BezierPatch;
