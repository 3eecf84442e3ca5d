// The replay script's parser (format in ReplayScript.h). nlohmann's accessors throw on a
// wrong type or a missing key; every event is parsed inside a try, so those become errors.
#include "ReplayScript.h"

// Only the key codes: no OpenGL header and no GLFW library are needed here.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include "tessera/core/FileIO.h"

namespace tessera::edit {
namespace {

using Json = nlohmann::json;

// A count of frames or steps, clamped to [lo, hi]. Converted only after the clamp: a JSON
// number such as 1e300 does not fit an int, and converting it would be undefined behaviour
// (nlohmann's get<int>() converts doubles unchecked).
Result<int> parseCount(const Json& j, int lo, int hi, const char* key, const std::string& where) {
    if (j.is_number_integer()) {
        if (j.is_number_unsigned()) return int(std::min<uint64_t>(j.get<uint64_t>(), uint64_t(hi)));
        return int(std::clamp<int64_t>(j.get<int64_t>(), lo, hi));
    }
    if (j.is_number_float() && std::isfinite(j.get<double>()))
        return int(std::clamp(j.get<double>(), double(lo), double(hi)));
    return makeError("{}: \"{}\" is not a finite number", where, key);
}

// The optional count `key` of object j, or `fallback`.
Result<int> parseCount(const Json& j, const char* key, int fallback, int lo, int hi,
                       const std::string& where) {
    if (!j.contains(key)) return fallback;
    return parseCount(j.at(key), lo, hi, key, where);
}

Result<ReplayTarget> parseTarget(const Json& j, const std::string& where) {
    ReplayTarget t;
    if (j.contains("widget")) {
        t.kind = ReplayTarget::Kind::Widget;
        t.name = j.at("widget").get<std::string>();
    } else if (j.contains("panel")) {
        t.kind = ReplayTarget::Kind::Image;
        t.name = j.at("panel").get<std::string>();
        if (t.name != "overlay" && t.name != "novel")
            return makeError("{}: panel '{}' shows no image (overlay or novel)", where, t.name);
        const auto& p = j.at("image_px");
        t.point = {p.at(0).get<double>(), p.at(1).get<double>()};
    } else if (j.contains("screen")) {
        const auto& p = j.at("screen");
        t.point = {p.at(0).get<double>(), p.at(1).get<double>()};
    } else {
        return makeError("{}: a target needs \"widget\", \"panel\" + \"image_px\" or \"screen\"", where);
    }
    return t;
}

Result<int> parseButton(const Json& j, const std::string& where) {
    const std::string b = j.get<std::string>();
    if (b == "left") return 0;
    if (b == "right") return 1;
    return makeError("{}: unknown button '{}' (left, right)", where, b);
}

// "ctrl+shift+z" -> modifiers and a GLFW key code.
Status parseKey(const std::string& text, ReplayEvent& e, const std::string& where) {
    std::string rest = text;
    for (;;) {
        const auto plus = rest.find('+');
        if (plus == std::string::npos || plus + 1 == rest.size()) break;
        const std::string mod = rest.substr(0, plus);
        if (mod == "ctrl") e.ctrl = true;
        else if (mod == "shift") e.shift = true;
        else if (mod == "alt") e.alt = true;
        else return makeError("{}: unknown modifier '{}' in key '{}'", where, mod, text);
        rest = rest.substr(plus + 1);
    }
    static const std::map<std::string, int> named{
        {"enter", GLFW_KEY_ENTER},   {"escape", GLFW_KEY_ESCAPE}, {"tab", GLFW_KEY_TAB},
        {"backspace", GLFW_KEY_BACKSPACE}, {"delete", GLFW_KEY_DELETE}, {"left", GLFW_KEY_LEFT},
        {"right", GLFW_KEY_RIGHT},   {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},
        {"home", GLFW_KEY_HOME},     {"end", GLFW_KEY_END},       {"space", GLFW_KEY_SPACE}};
    if (rest.size() == 1 && std::isalpha(static_cast<unsigned char>(rest[0])))
        e.key = GLFW_KEY_A + (std::tolower(static_cast<unsigned char>(rest[0])) - 'a');
    else if (rest.size() == 1 && std::isdigit(static_cast<unsigned char>(rest[0])))
        e.key = GLFW_KEY_0 + (rest[0] - '0');
    else if (auto it = named.find(rest); it != named.end())
        e.key = it->second;
    else
        return makeError("{}: unknown key '{}'", where, text);
    return {};
}

Result<ReplayEvent> parseEvent(const Json& j, const std::string& where) {
    if (!j.is_object()) return makeError("{}: not an object", where);
    ReplayEvent e;
    TESSERA_TRY(e.frame, parseCount(j, "frame", -1, -1, std::numeric_limits<int>::max(), where));
    if (j.contains("move")) {
        e.kind = ReplayEvent::Kind::Move;
        TESSERA_TRY(e.target, parseTarget(j.at("move"), where));
    } else if (j.contains("click")) {
        e.kind = ReplayEvent::Kind::Click;
        TESSERA_TRY(e.target, parseTarget(j.at("click"), where));
        if (j.contains("button")) {
            TESSERA_TRY(e.button, parseButton(j.at("button"), where));
        }
    } else if (j.contains("drag")) {
        e.kind = ReplayEvent::Kind::Drag;
        const Json& d = j.at("drag");
        TESSERA_TRY(e.target, parseTarget(d.at("from"), where));
        TESSERA_TRY(e.to, parseTarget(d.at("to"), where));
        TESSERA_TRY(e.steps, parseCount(d, "steps", 8, 1, 1000, where));
        if (e.target.kind != e.to.kind || e.target.name != e.to.name)
            return makeError("{}: a drag starts and ends on the same kind of target", where);
    } else if (j.contains("down") || j.contains("up")) {
        e.kind = j.contains("down") ? ReplayEvent::Kind::Down : ReplayEvent::Kind::Up;
        TESSERA_TRY(e.button, parseButton(j.contains("down") ? j.at("down") : j.at("up"), where));
    } else if (j.contains("key")) {
        e.kind = ReplayEvent::Kind::Key;
        TESSERA_CHECK(parseKey(j.at("key").get<std::string>(), e, where));
        TESSERA_TRY(e.frames, parseCount(j, "hold", 1, 1, 10000, where));
    } else if (j.contains("text")) {
        e.kind = ReplayEvent::Kind::Text;
        e.text = j.at("text").get<std::string>();
    } else if (j.contains("wait")) {
        e.kind = ReplayEvent::Kind::Wait;
        TESSERA_TRY(e.frames, parseCount(j.at("wait"), 1, 100000, "wait", where));
    } else if (j.contains("screenshot")) {
        e.kind = ReplayEvent::Kind::Screenshot;
        e.text = j.at("screenshot").get<std::string>();
    } else if (j.contains("dump")) {
        e.kind = ReplayEvent::Kind::Dump;
        e.text = j.at("dump").get<std::string>();
    } else {
        return makeError("{}: no action (move, click, drag, down, up, key, text, wait, screenshot, dump)", where);
    }
    return e;
}

}  // namespace

Result<std::vector<ReplayEvent>> loadReplay(const std::filesystem::path& file) {
    TESSERA_TRY(const std::string text, readTextFile(file));
    return parseReplay(text, file.string());
}

Result<std::vector<ReplayEvent>> parseReplay(std::string_view text, std::string_view where) {
    Json j;
    try {
        j = Json::parse(text.begin(), text.end());
    } catch (const std::exception& e) {
        return makeError("{}: not JSON: {}", where, e.what());
    }
    const Json* list = j.is_array() ? &j : (j.is_object() && j.contains("events") ? &j.at("events") : nullptr);
    if (!list || !list->is_array()) return makeError("{}: expected {{\"events\": [...]}}", where);
    std::vector<ReplayEvent> events;
    for (size_t i = 0; i < list->size(); ++i) {
        const std::string at = fmt::format("{}: event {}", where, i);
        try {
            TESSERA_TRY(auto e, parseEvent((*list)[i], at));
            events.push_back(std::move(e));
        } catch (const std::exception& e) {
            return makeError("{}: {}", at, e.what());
        }
    }
    return events;
}


}  // namespace tessera::edit
