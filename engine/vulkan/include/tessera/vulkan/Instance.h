#pragma once
// The Vulkan instance, with validation layers and a debug messenger that collects what the
// layers report (tests fail on any error or warning).

#include <vulkan/vulkan.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "tessera/core/Result.h"

namespace tessera::vk {

enum class Validation {
    Auto,     // on in debug builds or when TESSERA_VALIDATION=1, and only if installed
    Require,  // on; an error when the layers are not installed
    Off,
};

struct InstanceOptions {
    std::string appName = "tessera";
    Validation validation = Validation::Auto;
    // Also enable the synchronisation checks of the validation layers (slower).
    bool synchronizationValidation = false;
    // Extra instance extensions, e.g. the surface extensions GLFW asks for.
    std::vector<std::string> extensions;
};

// Messages of severity warning or error reported by the validation layers. Thread-safe:
// the layers may call back from any thread.
class ValidationLog {
public:
    void add(bool isError, std::string message);
    size_t errorCount() const { return m_errors.load(); }
    size_t warningCount() const { return m_warnings.load(); }
    std::vector<std::string> messages() const;
    void clear();

private:
    mutable std::mutex m_mutex;
    std::vector<std::string> m_messages;
    std::atomic<size_t> m_errors{0};
    std::atomic<size_t> m_warnings{0};
};

class Instance {
public:
    // Creates an instance for Vulkan 1.2; fails with a clear error when no loader or
    // driver is installed or the instance version is older than 1.2.
    static Result<Instance> create(const InstanceOptions& options);

    Instance() = default;
    ~Instance();
    Instance(Instance&& other) noexcept;
    Instance& operator=(Instance&& other) noexcept;
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;

    VkInstance handle() const { return m_instance; }
    bool validationEnabled() const { return m_messenger != VK_NULL_HANDLE; }
    // VK_EXT_debug_utils is enabled whenever the loader offers it (debug names).
    bool debugUtilsEnabled() const { return m_debugUtils; }
    // Messages the validation layers reported; never null on a created instance.
    ValidationLog& validationLog() const { return *m_log; }

private:
    void destroy();

    VkInstance m_instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT m_messenger = VK_NULL_HANDLE;
    bool m_debugUtils = false;
    // Heap-allocated so that the messenger's user pointer survives moves of the Instance.
    std::unique_ptr<ValidationLog> m_log;
};

// True when the environment asks for validation (TESSERA_VALIDATION=1).
bool validationRequestedByEnvironment();

}  // namespace tessera::vk
