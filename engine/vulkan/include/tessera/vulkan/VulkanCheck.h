#pragma once
// Every VkResult is checked, in release builds too: a failed call becomes an Error that
// names the call and the result code.

#include <vulkan/vulkan.h>

#include "tessera/core/Result.h"

namespace tessera::vk {

const char* resultName(VkResult result);
Status check(VkResult result, const char* call);

}  // namespace tessera::vk

// TESSERA_VK_CHECK(vkFunction, args...): calls the function and returns an Error naming it
// from the enclosing function when the result is not VK_SUCCESS.
#define TESSERA_VK_CHECK(fn, ...) TESSERA_CHECK(::tessera::vk::check(fn(__VA_ARGS__), #fn))
