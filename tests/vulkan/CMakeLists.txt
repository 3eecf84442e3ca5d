# Vulkan layer tests: headless, on whatever device exists (lavapipe in CI), with the
# validation layers on; they skip when the machine has no Vulkan device at all.
tessera_add_test(test_vulkan
  SOURCES VulkanFixture.cpp DeviceTest.cpp ComputeTest.cpp GraphicsTest.cpp TransferTest.cpp
          DeletionTest.cpp TimestampTest.cpp
  LIBS tessera::vulkan)

tessera_add_test(test_vulkan_window
  SOURCES VulkanFixture.cpp WindowTest.cpp
  LIBS tessera::vulkan_window)
