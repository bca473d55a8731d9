// @PROJECT@: the demos in demos/ with the abinitio tool's commands:
//   @PROJECT@ list | run [ID] | render ID --out F.png [--events SCRIPT] | gallery | view FILE | info
#include "abinitio/Main.h"

int main(int argc, char **argv) { return abinitio::Main(argc, argv); }
