target_sources(tessera_baker_lib PRIVATE
  CameraModelTable.cpp
  ColmapModel.cpp
  ColmapTextReader.cpp
  ColmapTextWriter.cpp
  ColmapBinaryReader.cpp
  ColmapBinaryWriter.cpp
  CameraModels.cpp
  ModelStats.cpp
  CaptureInfo.cpp
)
