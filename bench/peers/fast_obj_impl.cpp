// fast_obj_impl.cpp: fast_obj's implementation, compiled for the benchmarks only (a peer to compare the
// OBJ reader with, from /work/shared/peers; never part of the product). As fast_obj.c does.
#define FAST_OBJ_IMPLEMENTATION
#include "fast_obj.h"
