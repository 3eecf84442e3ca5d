// Runs inside createTesseraCore before the module starts (emscripten --pre-js). The package's
// zstd and Draco chunks are decoded by the npm libraries the caller passes in:
//   createTesseraCore({fzstd, draco})
// fzstd: the fzstd module (its synchronous decompress); draco: an instantiated draco3d
// decoder module (await DracoDecoderModule(...)). engine/format/src/ChunkCodecsWeb.cpp calls
// them through Module.tesseraCodecs.
Module["tesseraCodecs"] = Module["tesseraCodecs"] || {
  "zstdDecompress": Module["fzstd"] ? function (bytes) { return Module["fzstd"]["decompress"](bytes); } : null,
  "draco": Module["draco"] || null,
};
