// tessera-edit: inspects and corrects the labels of a Tessera scene package.
#include "EditorOptions.h"

int main(int argc, char** argv) { return tessera::edit::runEditorMain(argc, argv); }
