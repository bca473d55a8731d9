// Mesh.h: the book's mesh readers (ch. 15): ReadAsciiObj, ReadSTL. The book has the reader write
// class Mesh (sec. 15.7) and class Frame (sec. 22.2), so this header puts neither of the library's
// into the global namespace: the library's mesh class stays abinitio::Mesh.
#pragma once
#include "VecMat.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/MeshIO.h"

using abinitio::ReadAsciiObj;
using abinitio::ReadSTL;
using abinitio::SetVertexNormals;
using abinitio::WriteAsciiObj;
using abinitio::WriteSTL;
