// tessera-view: the viewer of Tessera scene packages (windowed, headless, screenshots).
#include "tessera/app/ViewerMain.h"

int main(int argc, char** argv) {
    return tessera::app::runViewer(argc, argv, [](auto& device, const auto& package, const auto& options) {
        return tessera::renderer::Renderer::open(device, package, options);
    });
}
