// abinitio: lists, runs, renders and checks the book's demos, reports the machine's OpenGL, and starts
// a student's own project (`abinitio new`, in New.cpp). The commands live in the library.
#include "abinitio/Main.h"

#include "abinitio/HugePages.h"

int main(int argc, char **argv) {
    abinitio::RestartWithHugePageMalloc(argv);  // first, while restarting repeats nothing (HugePages.h)
    return abinitio::Main(argc, argv);
}
