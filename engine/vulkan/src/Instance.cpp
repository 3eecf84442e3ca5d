#include "tessera/vulkan/Instance.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "tessera/core/Log.h"
#include "tessera/vulkan/VulkanCheck.h"

namespace tessera::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
    const bool isError = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    std::string message = data && data->pMessage ? data->pMessage : "(no message)";
    logError("vulkan validation {}: {}", isError ? "error" : "warning", message);
    static_cast<ValidationLog*>(user)->add(isError, std::move(message));
    return VK_FALSE;  // never abort the call: the test that made it reports the failure
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
    std::vector<VkLayerProperties> layers(count);
    if (vkEnumerateInstanceLayerProperties(&count, layers.data()) != VK_SUCCESS) return false;
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& layer) {
        return std::strcmp(layer.layerName, name) == 0;
    });
}

std::vector<std::string> availableExtensions(const char* layer) {
    uint32_t count = 0;
    std::vector<std::string> names;
    if (vkEnumerateInstanceExtensionProperties(layer, &count, nullptr) != VK_SUCCESS) return names;
    std::vector<VkExtensionProperties> props(count);
    if (vkEnumerateInstanceExtensionProperties(layer, &count, props.data()) != VK_SUCCESS)
        return names;
    for (const auto& p : props) names.emplace_back(p.extensionName);
    return names;
}

bool contains(const std::vector<std::string>& names, std::string_view name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

bool wantValidation(Validation validation) {
    switch (validation) {
        case Validation::Require:
            return true;
        case Validation::Off:
            return false;
        case Validation::Auto:
#ifndef NDEBUG
            return true;
#else
            return validationRequestedByEnvironment();
#endif
    }
    return false;
}

}  // namespace

void ValidationLog::add(bool isError, std::string message) {
    std::lock_guard lock(m_mutex);
    m_messages.push_back(std::move(message));
    (isError ? m_errors : m_warnings)++;
}

std::vector<std::string> ValidationLog::messages() const {
    std::lock_guard lock(m_mutex);
    return m_messages;
}

void ValidationLog::clear() {
    std::lock_guard lock(m_mutex);
    m_messages.clear();
    m_errors = 0;
    m_warnings = 0;
}

bool validationRequestedByEnvironment() {
    const char* value = std::getenv("TESSERA_VALIDATION");
    return value && std::strcmp(value, "1") == 0;
}

Result<Instance> Instance::create(const InstanceOptions& options) {
    uint32_t apiVersion = VK_API_VERSION_1_0;
    if (vkEnumerateInstanceVersion(&apiVersion) != VK_SUCCESS || apiVersion < VK_API_VERSION_1_2) {
        return makeError(
            "the Vulkan loader offers version {}.{}, Tessera needs Vulkan 1.2 or newer "
            "(install the packages scripts/setup installs)",
            VK_API_VERSION_MAJOR(apiVersion), VK_API_VERSION_MINOR(apiVersion));
    }

    bool validation = wantValidation(options.validation);
    if (validation && !hasLayer(kValidationLayer)) {
        if (options.validation == Validation::Require)
            return makeError("{} is not installed (Debian package vulkan-validationlayers)",
                             kValidationLayer);
        logInfo("vulkan: validation requested but {} is not installed", kValidationLayer);
        validation = false;
    }

    const std::vector<std::string> available = availableExtensions(nullptr);
    std::vector<std::string> extensions = options.extensions;
    for (const auto& name : extensions)
        if (!contains(available, name))
            return makeError("the Vulkan instance lacks extension {}", name);
    const bool debugUtils = contains(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils && !contains(extensions, VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
        extensions.emplace_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (validation && !debugUtils)
        return makeError("validation needs {}, which the loader lacks",
                         VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    const bool syncValidation =
        validation && options.synchronizationValidation &&
        contains(availableExtensions(kValidationLayer), VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    if (syncValidation) extensions.emplace_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);

    std::vector<const char*> extensionNames;
    for (const auto& name : extensions) extensionNames.push_back(name.c_str());
    std::vector<const char*> layers;
    if (validation) layers.push_back(kValidationLayer);

    VkApplicationInfo app{};

    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = options.appName.c_str();
    app.pEngineName = "tessera";
    app.apiVersion = VK_API_VERSION_1_2;

    Instance instance;
    instance.m_log = std::make_unique<ValidationLog>();
    instance.m_debugUtils = debugUtils;

    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{};

    messengerInfo.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onDebugMessage;
    messengerInfo.pUserData = instance.m_log.get();

    const VkValidationFeatureEnableEXT syncFeature =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{};
    features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &syncFeature;

    VkInstanceCreateInfo info{};

    info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = static_cast<uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = static_cast<uint32_t>(extensionNames.size());
    info.ppEnabledExtensionNames = extensionNames.data();
    // Chained so that instance creation and destruction are validated too.
    if (validation) {
        info.pNext = &messengerInfo;
        if (syncValidation) messengerInfo.pNext = &features;
    }
    TESSERA_VK_CHECK(vkCreateInstance, &info, nullptr, &instance.m_instance);

    if (validation) {
        auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance.m_instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!createMessenger) return makeError("vkCreateDebugUtilsMessengerEXT is missing");
        messengerInfo.pNext = nullptr;
        TESSERA_VK_CHECK(createMessenger, instance.m_instance, &messengerInfo, nullptr,
                         &instance.m_messenger);
    }
    logVerbose("vulkan: instance {}.{}, validation {}", VK_API_VERSION_MAJOR(apiVersion),
               VK_API_VERSION_MINOR(apiVersion), validation ? "on" : "off");
    return instance;
}

Instance::~Instance() {
    destroy();
}

Instance::Instance(Instance&& other) noexcept
    : m_instance(std::exchange(other.m_instance, VK_NULL_HANDLE)),
      m_messenger(std::exchange(other.m_messenger, VK_NULL_HANDLE)),
      m_debugUtils(other.m_debugUtils),
      m_log(std::move(other.m_log)) {}

Instance& Instance::operator=(Instance&& other) noexcept {
    if (this != &other) {
        destroy();
        m_instance = std::exchange(other.m_instance, VK_NULL_HANDLE);
        m_messenger = std::exchange(other.m_messenger, VK_NULL_HANDLE);
        m_debugUtils = other.m_debugUtils;
        m_log = std::move(other.m_log);
    }
    return *this;
}

void Instance::destroy() {
    if (m_messenger != VK_NULL_HANDLE) {
        auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(m_instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroyMessenger) destroyMessenger(m_instance, m_messenger, nullptr);
        m_messenger = VK_NULL_HANDLE;
    }
    if (m_instance != VK_NULL_HANDLE) vkDestroyInstance(m_instance, nullptr);
    m_instance = VK_NULL_HANDLE;
}

}  // namespace tessera::vk
