#pragma once
// Running tessera-edit under Xvfb from a test, and reading the PNGs it writes.
#include <fmt/format.h>
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace tessera::editor {

struct CommandResult {
    int exitCode = -1;
    std::string output;
};

// The command's exit status and its stdout + stderr.
inline CommandResult runCommand(const std::string& command) {
    CommandResult r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    size_t n = 0;
    while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.output.append(buffer, n);
    const int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// tessera-edit in a 1280x800 window on a virtual X server, with the validation layers.
inline std::string editorCommand(const std::string& arguments) {
    return fmt::format("xvfb-run -a -s '-screen 0 1280x800x24' '{}' {} --size 1280x800 --validation",
                       (std::filesystem::path(TESSERA_BIN_DIR) / "tessera-edit").string(), arguments);
}

struct Png {
    int w = 0, h = 0;
    std::vector<uint8_t> rgba;
    const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * size_t(w) + size_t(x)) * 4]; }
};

inline Png readPng(const std::filesystem::path& path) {
    Png png;
    int c = 0;
    unsigned char* data = stbi_load(path.string().c_str(), &png.w, &png.h, &c, 4);
    if (!data) return png;
    png.rgba.assign(data, data + size_t(png.w) * size_t(png.h) * 4);
    stbi_image_free(data);
    return png;
}

}  // namespace tessera::editor
