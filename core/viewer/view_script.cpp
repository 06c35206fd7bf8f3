#include "core/viewer/view_script.hpp"

#include "core/error.hpp"
#include "core/io/text_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace svogi {

namespace {

struct CommandSpec {
    const char* name;
    ViewCommandKind kind;
    int floats;  // float arguments
};

constexpr CommandSpec kCommands[] = {
    {"orbit", ViewCommandKind::Orbit, 2},
    {"look", ViewCommandKind::Look, 2},
    {"move", ViewCommandKind::Move, 3},
    {"dolly", ViewCommandKind::Dolly, 1},
    {"camera", ViewCommandKind::Camera, 0},
    {"reset", ViewCommandKind::Reset, 0},
    {"set", ViewCommandKind::Set, 0},
    {"drag", ViewCommandKind::Drag, 3},
    {"frames", ViewCommandKind::Frames, 0},
    {"still", ViewCommandKind::Still, 0},
    {"screenshot", ViewCommandKind::Screenshot, 0},
    {"windowshot", ViewCommandKind::WindowShot, 0},
    {"quit", ViewCommandKind::Quit, 0},
};

const CommandSpec* findCommand(std::string_view name) {
    for (const CommandSpec& c : kCommands)
        if (name == c.name)
            return &c;
    return nullptr;
}

const CommandSpec& specOf(ViewCommandKind kind) {
    for (const CommandSpec& c : kCommands)
        if (c.kind == kind)
            return c;
    throw Error("unknown view command kind");
}

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t')
            ++j;
        if (j > i)
            out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

// One command from its tokens (the command's name first).
ViewCommand parseCommand(const TextReader& r, std::vector<std::string_view> t) {
    const CommandSpec* spec = findCommand(t[0]);
    if (spec == nullptr)
        r.fail(
            fmt::format("unknown command '{}' (expected orbit, look, move, dolly, camera, "
                        "reset, set, drag, frames, still, screenshot, windowshot, repeat or quit)",
                        t[0]));
    ViewCommand c;
    c.kind = spec->kind;
    c.source = fmt::format("{}:{}", r.path(), r.line());
    const bool pivoted =
        spec->kind == ViewCommandKind::Orbit || spec->kind == ViewCommandKind::Dolly;
    if (pivoted && t.size() == static_cast<std::size_t>(spec->floats) + 5) {
        // ... about X Y Z
        const std::size_t about = static_cast<std::size_t>(spec->floats) + 1;
        if (t[about] != "about")
            r.fail(fmt::format("{}: expected 'about X Y Z' after the {}, not '{}'", t[0],
                               spec->floats == 1 ? "factor" : "angles", t[about]));
        c.hasPivot = true;
        for (std::size_t i = 0; i < 3; ++i) {
            c.pivot[i] = r.parseFloat(t[about + 1 + i]);
            if (!std::isfinite(c.pivot[i]))
                r.fail(
                    fmt::format("{} about: '{}' is not a finite number", t[0], t[about + 1 + i]));
        }
        t.resize(about);
    }
    const std::size_t args = t.size() - 1;
    auto expectArgs = [&](std::size_t n, const char* usage) {
        if (args != n)
            r.fail(fmt::format("{} takes {} ({} given)", t[0], usage, args));
    };
    switch (spec->kind) {
        case ViewCommandKind::Orbit:
        case ViewCommandKind::Look:
        case ViewCommandKind::Move:
        case ViewCommandKind::Dolly:
            expectArgs(static_cast<std::size_t>(spec->floats), spec->floats == 1 ? "one number"
                                                               : spec->floats == 2
                                                                   ? "two numbers"
                                                                   : "three numbers");
            for (int i = 0; i < spec->floats; ++i) {
                c.values[static_cast<std::size_t>(i)] =
                    r.parseFloat(t[static_cast<std::size_t>(i) + 1]);
                if (!std::isfinite(c.values[static_cast<std::size_t>(i)]))
                    r.fail(fmt::format("{}: '{}' is not a finite number", t[0],
                                       t[static_cast<std::size_t>(i) + 1]));
            }
            if (spec->kind == ViewCommandKind::Dolly && !(c.values[0] > 0.0f))
                r.fail(fmt::format("dolly {}: the factor must be positive", t[1]));
            break;
        case ViewCommandKind::Camera:
            expectArgs(1, "a camera index");
            c.count = static_cast<int>(r.parseInt(t[1]));
            if (c.count < 0)
                r.fail(fmt::format("camera {}: the index is negative", t[1]));
            break;
        case ViewCommandKind::Frames:
            if (args > 1)
                r.fail(fmt::format("frames takes at most one count ({} given)", args));
            c.count = args == 0 ? 1 : static_cast<int>(r.parseInt(t[1]));
            if (c.count < 1)
                r.fail(fmt::format("frames {}: the count must be at least 1", t[1]));
            break;
        case ViewCommandKind::Drag:
            expectArgs(4, "a mesh name and three numbers");
            c.key = std::string(t[1]);
            for (std::size_t i = 0; i < 3; ++i) {
                c.values[i] = r.parseFloat(t[i + 2]);
                if (!std::isfinite(c.values[i]))
                    r.fail(fmt::format("drag: '{}' is not a finite number", t[i + 2]));
            }
            break;
        case ViewCommandKind::Set:
            expectArgs(2, "a setting and a value");
            c.key = std::string(t[1]);
            c.value = std::string(t[2]);
            break;
        case ViewCommandKind::Screenshot:
        case ViewCommandKind::WindowShot:
            expectArgs(1, "a file");
            c.value = std::string(t[1]);
            break;
        default:
            expectArgs(0, "no argument");
    }
    return c;
}

std::string number(float v) {
    return fmt::format("{:.9g}", v);
}

}  // namespace

bool ViewCommand::movesCamera() const {
    switch (kind) {
        case ViewCommandKind::Orbit:
        case ViewCommandKind::Look:
        case ViewCommandKind::Move:
        case ViewCommandKind::Dolly:
        case ViewCommandKind::Camera:
        case ViewCommandKind::Reset:
            return true;
        default:
            return false;
    }
}

std::vector<ViewCommand> parseViewScript(std::string_view text, const std::string& source) {
    TextReader r(source, text);
    std::vector<ViewCommand> commands;
    std::string_view line;
    while (r.nextLine(line)) {
        const std::size_t hash = line.find('#');
        std::vector<std::string_view> t = tokens(line.substr(0, hash));
        if (t.empty())
            continue;
        if (t[0] == "repeat") {
            if (t.size() < 3)
                r.fail("repeat takes a count and a command");
            const int64_t n = r.parseInt(t[1]);
            if (n < 1 || n > 1000000)
                r.fail(fmt::format("repeat {}: the count must be 1 to 1000000", t[1]));
            const ViewCommand c = parseCommand(r, {t.begin() + 2, t.end()});
            ViewCommand frame;
            frame.source = c.source;
            for (int64_t i = 0; i < n; ++i) {
                commands.push_back(c);
                commands.push_back(frame);
            }
            continue;
        }
        commands.push_back(parseCommand(r, t));
    }
    return commands;
}

std::vector<ViewCommand> loadViewScript(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    SVOGI_CHECK(f.good(), "{}: input script not found or not readable", path);
    std::ostringstream s;
    s << f.rdbuf();
    return parseViewScript(s.str(), path);
}

std::string formatViewCommand(const ViewCommand& c) {
    const CommandSpec& spec = specOf(c.kind);
    const std::string about = c.hasPivot ? fmt::format(" about {} {} {}", number(c.pivot[0]),
                                                       number(c.pivot[1]), number(c.pivot[2]))
                                         : std::string();
    switch (c.kind) {
        case ViewCommandKind::Orbit:
            return fmt::format("{} {} {}{}", spec.name, number(c.values[0]), number(c.values[1]),
                               about);
        case ViewCommandKind::Look:
            return fmt::format("{} {} {}", spec.name, number(c.values[0]), number(c.values[1]));
        case ViewCommandKind::Move:
            return fmt::format("{} {} {} {}", spec.name, number(c.values[0]), number(c.values[1]),
                               number(c.values[2]));
        case ViewCommandKind::Dolly:
            return fmt::format("{} {}{}", spec.name, number(c.values[0]), about);
        case ViewCommandKind::Camera:
        case ViewCommandKind::Frames:
            return fmt::format("{} {}", spec.name, c.count);
        case ViewCommandKind::Set:
            return fmt::format("{} {} {}", spec.name, c.key, c.value);
        case ViewCommandKind::Drag:
            return fmt::format("{} {} {} {} {}", spec.name, c.key, number(c.values[0]),
                               number(c.values[1]), number(c.values[2]));
        case ViewCommandKind::Screenshot:
        case ViewCommandKind::WindowShot:
            return fmt::format("{} {}", spec.name, c.value);
        default:
            return spec.name;
    }
}

}  // namespace svogi
