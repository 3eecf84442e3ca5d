#pragma once
// Helpers of the viewer tests: running tessera-view (in-process with a stand-in renderer,
// or the built binary), reading PNGs back, and the inputs they need.

#include <gtest/gtest.h>
#include <stb_image.h>

#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <vector>

namespace tessera::app::test {

namespace fs = std::filesystem;

struct RunResult {
    int exitCode = -1;
    std::string output;  // stdout + stderr
};

inline fs::path scratchDir(const std::string& name) {
    const fs::path dir = fs::path(TESSERA_TEST_OUTPUT_DIR) / "viewer" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

inline std::string shellQuote(const std::string& s) {
    std::string out(1, '\'');
    for (char c : s) {
        if (c == '\'') out.append("'\\''");
        else out.push_back(c);
    }
    out.push_back('\'');
    return out;
}

// Runs a shell command line, capturing its output and exit code.
inline RunResult runCommand(const std::string& command) {
    RunResult result;
    FILE* pipe = popen(fmt::format("{} 2>&1", command).c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    size_t n = 0;
    while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
    const int status = pclose(pipe);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

inline std::string commandLine(const fs::path& program, const std::vector<std::string>& args) {
    std::string line = shellQuote(program.string());
    for (const auto& a : args) {
        line.push_back(' ');
        line.append(shellQuote(a));
    }
    return line;
}

inline bool haveProgram(const std::string& name) {
    return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

struct Png {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    const uint8_t* at(int x, int y) const {
        return &rgba[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4];
    }
};

inline Png readPng(const fs::path& path) {
    Png png;
    int channels = 0;
    unsigned char* data = stbi_load(path.string().c_str(), &png.width, &png.height, &channels, 4);
    if (!data) return png;
    png.rgba.assign(data, data + static_cast<size_t>(png.width) * static_cast<size_t>(png.height) * 4);
    stbi_image_free(data);
    return png;
}

inline void writeBytes(const fs::path& path, const std::vector<std::byte>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline std::vector<std::byte> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::byte> bytes(chars.size());
    std::memcpy(bytes.data(), chars.data(), chars.size());
    return bytes;
}

// The committed v1.0 fixture package of the format tests: valid, tiny.
inline fs::path fixturePackage() {
    return fs::path(TESSERA_SOURCE_DIR) / "tests/format/fixtures/v1_0.tpk";
}

}  // namespace tessera::app::test
