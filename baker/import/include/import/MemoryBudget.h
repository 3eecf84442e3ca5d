#pragma once
// The memory a bake or a densify keeps view data in when the user names no budget.

#include <cstdint>

namespace tessera::baker {

// Half the machine's physical memory.
std::uint64_t defaultMemoryBudget();

}  // namespace tessera::baker
