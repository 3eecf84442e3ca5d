#pragma once
// Every VkResult is checked, in release builds too: a failed call becomes an Error that
// names the call and the result code.

#include <vulkan/vulkan.h>

#include "tessera/core/Result.h"

namespace tessera::vk {

const char* resultName(VkResult result);
Status check(VkResult result, const char* call);

}  // namespace tessera::vk
