// fake-view: tessera-view's whole program over the stand-in renderer (tests only), so that
// the window, the panel and --screenshot can be tested under Xvfb before and without a
// real scene.
#include "FakeRenderer.h"
#include "tessera/app/ViewerMain.h"

int main(int argc, char** argv) { return tessera::app::runViewer(argc, argv, tessera::app::test::openFake); }
