target_sources(tessera_baker_lib PRIVATE
  CameraModelTable.cpp
  ColmapModel.cpp
  ColmapTextReader.cpp
  ColmapTextFormat.cpp
  ColmapTextWriter.cpp
  ColmapTextStream.cpp
  ObservationSort.cpp
  SpillFile.cpp
  ColmapBinaryReader.cpp
  ColmapBinaryWriter.cpp
  CameraModels.cpp
  ModelStats.cpp
  CaptureInfo.cpp
)
