// SceneFile.cpp: parsing, formatting and atomic writing of scene files; ray-mesh picking.
#include "abinitio/SceneFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "abinitio/FileCheck.h"

namespace abinitio {

namespace {

const char *kMagic = "abinitio-scene";

// A path in quotes, with the two characters that would end or confuse it escaped.
std::string Quote(const std::string &s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + '"';
}

// True for the characters a path in a scene file may not hold: they could not be read back (a
// newline ends the line) or would be invisible in it.
bool ControlCharacter(char c) { return (unsigned char)c < 0x20 || c == 0x7f; }

// The first path of entries holding a control character, or null if none does.
const std::string *PathWithControlCharacter(const std::vector<SceneEntry> &entries) {
    for (const SceneEntry &e : entries)
        for (const std::string *path : {&e.mesh, &e.texture})
            if (std::any_of(path->begin(), path->end(), ControlCharacter)) return path;
    return nullptr;
}

// Removes the temporaries (".NAME.XXXXXX" beside NAME) that saves killed mid-write left behind. Only
// those untouched for a minute go, so a save running now in another process keeps its own.
void RemoveStaleTemporaries(const std::filesystem::path &target) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string prefix = "." + target.filename().string() + ".";
    auto now = fs::file_time_type::clock::now();
    for (const fs::directory_entry &e : fs::directory_iterator(dir, ec)) {
        std::string name = e.path().filename().string();
        if (name.size() != prefix.size() + 6 || name.compare(0, prefix.size(), prefix) != 0) continue;
        if (!e.is_regular_file(ec) || e.is_symlink(ec)) continue;
        auto modified = e.last_write_time(ec);
        if (!ec && now - modified > std::chrono::minutes(1)) fs::remove(e.path(), ec);
    }
}

// Splits a line into words: runs of non-blanks, or quoted strings (with \" and \\); false with *why on
// an unterminated quote or a control character in a word, quoted or not (a newline cannot be in a
// line anyway).
bool Words(const std::string &line, std::vector<std::string> &words, std::vector<bool> &quoted,
           std::string *why) {
    size_t i = 0, n = line.size();
    while (true) {
        while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) i++;
        if (i >= n || line[i] == '#') return true;
        std::string w;
        if (line[i] == '"') {
            for (i++;; i++) {
                if (i >= n) return *why = "unterminated quoted path", false;
                if (line[i] == '"') break;
                if (line[i] == '\\' && i + 1 < n) i++;
                if (ControlCharacter(line[i]))
                    return *why = "control character (code " + std::to_string(int(line[i])) +
                                  ") inside a quoted path",
                           false;
                w += line[i];
            }
            i++;
            quoted.push_back(true);
        } else {
            for (; i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r'; i++) {
                // refused here too, or a scene would read that could not be saved (Write refuses them)
                if (ControlCharacter(line[i]))
                    return *why = "control character (code " + std::to_string(int(line[i])) + ") in a word",
                           false;
                w += line[i];
            }
            quoted.push_back(false);
        }
        words.push_back(w);
    }
}

// A whole word as a finite float (locale-independent, unlike strtof); false otherwise.
bool Number(const std::string &w, float &f) {
    const char *b = w.data(), *e = b + w.size();
    if (b != e && *b == '+') b++;
    auto [end, ec] = std::from_chars(b, e, f);
    return ec == std::errc() && end == e && std::isfinite(f);
}

// The shortest text that reads back as exactly f.
std::string Text(float f) {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, f);
    return ec == std::errc() ? std::string(buf, end) : "0";
}

}  // namespace

std::string SceneFile::Format(const std::vector<SceneEntry> &entries) {
    std::string s = std::string(kMagic) + " " + std::to_string(kVersion) + "\n";
    s += "# mesh texture|- r g b, then toWorld's 16 numbers in row order\n";
    for (const SceneEntry &e : entries) {
        s += Quote(e.mesh) + " " + (e.texture.empty() ? std::string("-") : Quote(e.texture));
        for (int i = 0; i < 3; i++) s += " " + Text((&e.color.x)[i]);
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) s += " " + Text(e.toWorld[r][c]);
        s += "\n";
    }
    return s;
}

bool SceneFile::Parse(const std::string &text, const std::string &file, std::vector<SceneEntry> *entries,
                      std::string *error) {
    std::vector<SceneEntry> parsed;
    std::istringstream in(text);
    std::string line;
    bool header = false;
    auto fail = [&](int n, const std::string &why) {
        if (error) *error = file + ":" + std::to_string(n) + ": " + why;
        return false;
    };
    int n = 0;
    while (std::getline(in, line)) {
        n++;
        std::vector<std::string> w;
        std::vector<bool> quoted;
        std::string why;
        if (!Words(line, w, quoted, &why)) return fail(n, why);
        if (w.empty()) continue;
        if (!header) {
            if (w.size() != 2 || w[0] != kMagic)
                return fail(n, std::string("not a scene file (expected '") + kMagic + " " +
                                   std::to_string(kVersion) + "')");
            if (w[1] != std::to_string(kVersion)) return fail(n, "unsupported scene version '" + w[1] + "'");
            header = true;
            continue;
        }
        if (w.size() != 21)
            return fail(n, "expected 21 fields (mesh, texture, 3 colour, 16 matrix), found " +
                               std::to_string(w.size()));
        SceneEntry e;
        e.line = n;
        e.mesh = w[0];
        if (e.mesh.empty()) return fail(n, "empty mesh path");
        e.texture = (w[1] == "-" && !quoted[1]) ? "" : w[1];
        float f[19];
        for (int i = 0; i < 19; i++)
            if (!Number(w[i + 2], f[i])) return fail(n, "'" + w[i + 2] + "' is not a finite number");
        e.color = vec3(f[0], f[1], f[2]);
        for (int i = 0; i < 3; i++)
            if (f[i] < 0 || f[i] > 1) return fail(n, "colour components must be in 0..1");
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) e.toWorld[r][c] = f[3 + 4 * r + c];
        parsed.push_back(e);
    }
    if (!header) return fail(std::max(n, 1), "empty file: no scene header");
    *entries = std::move(parsed);
    return true;
}

bool SceneFile::Read(const std::string &path, std::vector<SceneEntry> *entries, std::string *error) {
    std::string text;
    if (!ReadTextFile(path, text, error)) return false;
    return Parse(text, path, entries, error);
}

bool SceneFile::Write(const std::string &path, const std::vector<SceneEntry> &entries, std::string *error) {
    // Refused rather than written, since Read would refuse it: a scene that cannot be read back is lost.
    if (const std::string *bad = PathWithControlCharacter(entries)) {
        if (error) *error = path + ": cannot save the path \"" + *bad + "\": it holds a control character";
        return false;
    }
    std::string text = Format(entries);
    // Through a symbolic link the scene goes to the link's target: renaming over the link itself would
    // replace it with a regular file and leave the target stale.
    std::string real = path;
    std::error_code ec;
    if (std::filesystem::is_symlink(path, ec)) {
        std::filesystem::path resolved = std::filesystem::weakly_canonical(path, ec);
        if (!ec) real = resolved.string();
    }
    std::filesystem::path target(real);
    std::string dir = target.has_parent_path() ? target.parent_path().string() : ".";
    std::string temp = (std::filesystem::path(dir) / ("." + target.filename().string() + ".XXXXXX")).string();
    auto fail = [&](const std::string &what, int fd) {
        std::string why = std::strerror(errno);
        if (fd >= 0) close(fd);
        if (fd >= 0) unlink(temp.c_str());
        if (error) *error = path + ": " + what + ": " + why;
        return false;
    };
    int fd = mkstemp(temp.data());
    if (fd < 0) return fail("cannot create a temporary file in " + dir, -1);
    for (size_t done = 0; done < text.size();) {
        ssize_t k = write(fd, text.data() + done, text.size() - done);
        if (k < 0 && errno == EINTR) continue;
        if (k <= 0) return fail("write failed", fd);
        done += size_t(k);
    }
    // mkstemp makes the file private (0600): keep the permissions of the file replaced, else the usual ones.
    struct stat old;
    fchmod(fd, stat(real.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644);
    if (fsync(fd) != 0) return fail("cannot flush", fd);
    if (close(fd) != 0) {
        std::string why = std::strerror(errno);
        unlink(temp.c_str());
        if (error) *error = path + ": cannot close: " + why;
        return false;
    }
    if (std::rename(temp.c_str(), real.c_str()) != 0) {
        std::string why = std::strerror(errno);
        unlink(temp.c_str());
        if (error) *error = path + ": cannot replace: " + why;
        return false;
    }
    RemoveStaleTemporaries(target);
    return true;
}

std::string SceneFile::DefaultPath() {
    const char *env = std::getenv("ABINITIO_SCENE");
    return env && *env ? env : "abinitio.scene";
}

float RayMeshDistance(vec3 origin, vec3 dir, const std::vector<vec3> &points,
                      const std::vector<int3> &triangles, const mat4 &toWorld) {
    std::vector<vec3> world(points.size());
    for (size_t i = 0; i < points.size(); i++) world[i] = Vec3(toWorld * vec4(points[i], 1));
    float best = -1;
    int n = int(world.size());
    for (const int3 &t : triangles) {
        if (t.i1 < 0 || t.i2 < 0 || t.i3 < 0 || t.i1 >= n || t.i2 >= n || t.i3 >= n) continue;
        vec3 a = world[t.i1], e1 = world[t.i2] - a, e2 = world[t.i3] - a;
        vec3 p = cross(dir, e2);
        float det = dot(e1, p);
        if (std::fabs(det) < 1e-12f) continue;  // the ray is in the triangle's plane
        float inv = 1 / det;
        vec3 s = origin - a;
        float u = dot(s, p) * inv;
        if (u < 0 || u > 1) continue;
        vec3 q = cross(s, e1);
        float v = dot(dir, q) * inv;
        if (v < 0 || u + v > 1) continue;
        float d = dot(e2, q) * inv;
        if (d > 0 && (best < 0 || d < best)) best = d;
    }
    return best;
}

}  // namespace abinitio
