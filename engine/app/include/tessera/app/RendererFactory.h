#pragma once
// How tessera-view makes its renderer: Renderer::open in the program, a stand-in in tests.

#include <filesystem>
#include <functional>
#include <memory>

#include "tessera/core/Result.h"
#include "tessera/renderer/Renderer.h"
#include "tessera/vulkan/Device.h"

namespace tessera::app {

using RendererFactory = std::function<Result<std::unique_ptr<renderer::Renderer>>(
    vk::Device&, const std::filesystem::path&, const renderer::RendererOptions&)>;

}  // namespace tessera::app
