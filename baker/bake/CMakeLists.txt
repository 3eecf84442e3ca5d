# The bake driver: runs import, the per-view stages, selection and pack over the views in
# a bounded-memory schedule, with exposure compensation and the label and ground-truth
# reports.
tessera_baker_library(bake
  Bake.cpp
  BakeSchedule.cpp
  Exposure.cpp
  GroundTruthReport.cpp
  LabelTable.cpp
  SuperpixelScale.cpp
  ViewWork.cpp
)
target_link_libraries(tessera_baker_bake
  PUBLIC tessera::baker_stages tessera::baker_shard tessera::baker_import tessera::core
    nlohmann_json::nlohmann_json ${OpenCV_LIBS}
  PRIVATE tessera::baker_package tessera::format TBB::tbb)
