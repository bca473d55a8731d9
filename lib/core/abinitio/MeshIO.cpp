// MeshIO.cpp: STL and OBJ readers and writers. The readers load the whole file and parse it in one
// pass with std::from_chars (correctly rounded, locale-free), without per-line allocations.
#include "abinitio/MeshIO.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <string_view>

#include "abinitio/FileCheck.h"
#include "abinitio/MeshBasics.h"
#include "abinitio/MeshTopology.h"

namespace abinitio {

namespace {

static_assert(std::endian::native == std::endian::little, "binary STL is read with memcpy");

// Sets *error to "file:line: message" (line 0 leaves the line out) and returns false.
bool Fail(std::string *error, const std::string &filename, int line, std::string_view message) {
    if (error) {
        *error = filename;
        if (line > 0) *error += ":" + std::to_string(line);
        *error += ": ";
        error->append(message);
    }
    return false;
}

// A whole file in memory. It is mapped rather than read: reading copies the bytes into fresh memory,
// whose first touch costs more than the parse itself on large files. `data` points into the mapping,
// or into `heap` for a small or transcoded file.
struct FileBytes {
    const char *data = "";
    size_t size = 0;
    std::unique_ptr<char[]> heap;
    void *map = nullptr;
    size_t mapSize = 0;
    FileBytes() = default;
    FileBytes(const FileBytes &) = delete;
    FileBytes &operator=(const FileBytes &) = delete;
    ~FileBytes() {
        if (map) munmap(map, mapSize);
    }
};

// Loads the whole of filename; false with a message for a missing, unreadable or non-regular file.
bool ReadWholeFile(const std::string &filename, FileBytes &bytes, std::string *error) {
    // O_NONBLOCK: a FIFO with no writer would otherwise block open() forever; fstat then refuses it.
    int fd = open(filename.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Fail(error, filename, 0, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        const char *why = NotRegularReason(st.st_mode);
        return Fail(error, filename, 0, why ? why : "cannot read its type");
    }
    bytes.size = size_t(st.st_size);
    if (bytes.size >= (4u << 20)) {  // below a few MB, mapping costs more than it saves
        void *m = mmap(nullptr, bytes.size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (m != MAP_FAILED) {
            close(fd);
            bytes.map = m, bytes.mapSize = bytes.size, bytes.data = static_cast<const char *>(m);
            return true;
        }
    }
    // small files (or no mapping): an ordinary read
    bytes.heap.reset(new char[bytes.size + 1]);
    size_t got = 0;
    while (got < bytes.size) {
        ssize_t r = read(fd, bytes.heap.get() + got, bytes.size - got);
        if (r <= 0) break;
        got += size_t(r);
    }
    close(fd);
    if (got != bytes.size) return Fail(error, filename, 0, "read error");
    bytes.data = bytes.heap.get();
    return true;
}

// Writes bytes to a temporary file beside filename, then renames it over filename: a reader of
// filename never sees a half-written file, and a failed write leaves the old file alone.
bool WriteFileAtomically(const std::string &filename, const std::string &bytes, std::string *error) {
    static std::atomic<unsigned> counter{0};
    std::string temp = filename + ".tmp" + std::to_string(getpid()) + "-" + std::to_string(counter++);
    std::FILE *f = std::fopen(temp.c_str(), "wb");
    if (!f) return Fail(error, filename, 0, std::string("cannot create: ") + std::strerror(errno));
    bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    ok = (std::fflush(f) == 0) && ok;
    ok = (std::fclose(f) == 0) && ok;
    if (ok && std::rename(temp.c_str(), filename.c_str()) == 0) return true;
    std::string why = std::strerror(errno);
    std::remove(temp.c_str());
    return Fail(error, filename, 0, "cannot write: " + why);
}

// Space, tab and the rarer blanks; '\r' too, so CRLF files need no special case inside a line.
inline bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The next blank-separated token of [p, end), advancing p past it; empty at the end of the line.
inline std::string_view NextToken(const char *&p, const char *end) {
    while (p < end && IsBlank(*p)) p++;
    const char *b = p;
    while (p < end && !IsBlank(*p)) p++;
    return std::string_view(b, size_t(p - b));
}

// The token quoted for an error message, shortened so a megabyte of garbage stays one line.
std::string Quote(std::string_view token) {
    std::string s(token.substr(0, 40));
    for (char &c : s)
        if ((unsigned char)c < 32 || (unsigned char)c > 126) c = '?';
    return "'" + s + (token.size() > 40 ? "...'" : "'");
}

// Parses a whole token as a finite float; on failure sets problem. Accepts a leading '+' and
// forms like "2." and ".5" (std::from_chars takes neither a '+' nor hex without a prefix here).
bool ParseFloat(std::string_view token, float &out, std::string &problem) {
    const char *b = token.data(), *e = b + token.size();
    if (b < e && *b == '+') b++;
    if (b == e || *b == '+') {
        problem = token.empty() ? "missing number" : "malformed number " + Quote(token);
        return false;
    }
    auto [ptr, ec] = std::from_chars(b, e, out);
    if (ec == std::errc::result_out_of_range && ptr == e) {
        // from_chars refuses underflow too; a tiny value is fine as its nearest float (maybe 0)
        double d = 0;
        auto r = std::from_chars(b, e, d);
        if (r.ec == std::errc() && std::fabs(d) < 1) {
            out = float(d);
            return true;
        }
        problem = "number out of range " + Quote(token);
        return false;
    }
    if (ec != std::errc() || ptr != e) {
        problem = "malformed number " + Quote(token);
        return false;
    }
    if (!std::isfinite(out)) {
        problem = "not a finite number " + Quote(token);
        return false;
    }
    return true;
}

// Parses a whole token as an int (a leading '+' allowed).
bool ParseInt(std::string_view token, int &out) {
    const char *b = token.data(), *e = b + token.size();
    if (b < e && *b == '+') b++;
    if (b == e || *b == '+' || (*b == '-' && b + 1 < e && b[1] == '+')) return false;
    auto [ptr, ec] = std::from_chars(b, e, out);
    return ec == std::errc() && ptr == e;
}

// The whole rest of a line without surrounding blanks (a group or material name may hold spaces).
std::string_view RestOfLine(const char *p, const char *end) {
    while (p < end && IsBlank(*p)) p++;
    while (end > p && IsBlank(end[-1])) end--;
    return std::string_view(p, size_t(end - p));
}

// ---------------------------------------------------------------- STL

// Fills points/normals (per-vertex facet normals) from a binary STL of n triangles.
bool ParseBinarySTL(const FileBytes &bytes, uint32_t n, const std::string &filename,
                    std::vector<vec3> &points, std::vector<vec3> &normals, std::string *error) {
    points.resize(size_t(n) * 3);
    normals.resize(size_t(n) * 3);
    const char *rec = bytes.data + 84;
    for (uint32_t t = 0; t < n; t++, rec += 50) {
        float f[12];
        std::memcpy(f, rec, sizeof(f));
        for (float x : f)
            if (!std::isfinite(x))
                return Fail(error, filename, 0,
                            "triangle " + std::to_string(t + 1) + " has a non-finite number");
        vec3 *p = &points[size_t(t) * 3];
        p[0] = vec3(f + 3), p[1] = vec3(f + 6), p[2] = vec3(f + 9);
        vec3 nrm(f);
        if (nrm == vec3(0, 0, 0)) nrm = TriangleNormal(p[0], p[1], p[2]);
        normals[size_t(t) * 3] = normals[size_t(t) * 3 + 1] = normals[size_t(t) * 3 + 2] = nrm;
    }
    return true;
}

// Fills points/normals from ASCII STL text: one or more "solid ... endsolid" blocks of
// "facet normal n n n / outer loop / vertex x y z (x3) / endloop / endfacet".
bool ParseAsciiSTL(const FileBytes &bytes, const std::string &filename, std::vector<vec3> &points,
                   std::vector<vec3> &normals, std::string *error) {
    const char *p = bytes.data, *end = p + bytes.size;
    int line = 1, nSolids = 0, facetVertices = -1;  // -1: outside a facet
    vec3 facetNormal;
    std::string problem;
    // tokens may span lines in principle, so the tokenizer counts newlines itself
    auto next = [&]() -> std::string_view {
        while (p < end && (IsBlank(*p) || *p == '\n')) line += *p++ == '\n';
        const char *b = p;
        while (p < end && !IsBlank(*p) && *p != '\n') p++;
        return std::string_view(b, size_t(p - b));
    };
    auto readVec3 = [&](vec3 &v) {
        for (int i = 0; i < 3; i++)
            if (!ParseFloat(next(), v[i], problem)) return false;
        return true;
    };
    auto skipLine = [&]() {
        while (p < end && *p != '\n') p++;
    };
    for (std::string_view tok = next(); !tok.empty(); tok = next()) {
        if (tok == "solid") {
            nSolids++;
            skipLine();  // the solid's name, which may hold anything
        } else if (tok == "endsolid") {
            skipLine();
        } else if (tok == "facet") {
            if (facetVertices >= 0) return Fail(error, filename, line, "'facet' inside a facet");
            if (next() != "normal") return Fail(error, filename, line, "expected 'normal' after 'facet'");
            if (!readVec3(facetNormal)) return Fail(error, filename, line, problem);
            facetVertices = 0;
        } else if (tok == "outer") {
            if (next() != "loop") return Fail(error, filename, line, "expected 'loop' after 'outer'");
        } else if (tok == "vertex") {
            if (facetVertices < 0) return Fail(error, filename, line, "vertex outside a facet");
            if (++facetVertices > 3) return Fail(error, filename, line, "facet with more than 3 vertices");
            vec3 v;
            if (!readVec3(v)) return Fail(error, filename, line, problem);
            points.push_back(v);
        } else if (tok == "endloop") {
        } else if (tok == "endfacet") {
            if (facetVertices != 3)
                return Fail(
                    error, filename, line,
                    "facet with " + std::to_string(std::max(facetVertices, 0)) + " vertices (needs 3)");
            size_t i = points.size() - 3;
            vec3 nrm = facetNormal == vec3(0, 0, 0) ? TriangleNormal(points[i], points[i + 1], points[i + 2])
                                                    : facetNormal;
            normals.insert(normals.end(), 3, nrm);
            facetVertices = -1;
        } else {
            return Fail(error, filename, line, "unexpected " + Quote(tok) + " in ASCII STL");
        }
    }
    if (facetVertices >= 0) return Fail(error, filename, line, "file ends inside a facet");
    if (nSolids == 0) return Fail(error, filename, 0, "no 'solid' in ASCII STL");
    return true;
}

// Appends a float in the shortest form that reads back to the same value.
void AppendFloat(std::string &out, float f) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof(buf), f);
    out.append(buf, r.ptr);
}

// ---------------------------------------------------------------- OBJ

// One distinct corner triplet (0-based v, vt, vn; -1 when absent or not wanted), chained per point.
struct CornerKey {
    int v, vt, vn, next;
};

// The largest index of one kind seen so far and the line of its first use, for range errors that
// can only be judged at the end (a positive index may refer to an element defined further down).
struct IndexUse {
    int largest = -1, line = 0;
};

// The OBJ parser's state; Parse does the work, one line at a time.
struct ObjParser {
    const std::string &filename;
    bool wantNormals, wantUvs;
    ObjInfo *info;
    std::string *error;

    std::vector<vec3> positions, fileNormals;
    std::vector<vec2> fileUvs;
    std::vector<int> head;        // per point: first CornerKey index, or -1
    std::vector<CornerKey> keys;  // one per output vertex
    std::vector<int3> triangles;
    std::vector<int> face;  // the current face's vertices; reused, so no allocation per line
    IndexUse uses[3];       // v, vt, vn
    int maxIndex = 0;       // no file of this size can define more elements (a "v" line takes 8 bytes)
    int nFaces = 0;
    std::string problem;

    // Resolves one index token against count elements so far: 1-based, or negative (relative).
    bool Resolve(std::string_view token, int count, int kind, int line, int &index) {
        static const char *names[3] = {"vertex", "texture", "normal"};
        int i;
        if (!ParseInt(token, i)) {
            problem = std::string("malformed ") + names[kind] + " index " + Quote(token);
            return false;
        }
        if (i == 0) {
            problem = std::string(names[kind]) + " index 0 (OBJ indices start at 1)";
            return false;
        }
        if (i < 0) {
            if (-int64_t(i) > count) {
                problem = std::string("relative ") + names[kind] + " index " + std::to_string(i) +
                          " but only " + std::to_string(count) + " defined so far";
                return false;
            }
            index = count + i;
            return true;
        }
        index = i - 1;
        if (kind == 0 && index >= count && index > maxIndex) {
            // refused at once (it would size the per-point table): no file this small holds that many
            problem = std::string(names[kind]) + " index " + std::to_string(i) + " out of range";
            return false;
        }
        if (index > uses[kind].largest) uses[kind] = {index, line};
        return true;
    }

    // The vertex for triplet (v, vt, vn), made on first sight.
    int Vertex(int v, int vt, int vn) {
        if (size_t(v) >= head.size()) head.resize(std::max(size_t(v) + 1, head.size() * 2), -1);
        for (int k = head[v]; k >= 0; k = keys[k].next)
            if (keys[k].vt == vt && keys[k].vn == vn) return k;
        keys.push_back({v, vt, vn, head[v]});
        return head[v] = int(keys.size()) - 1;
    }

    // An "f" line: corners v, v/vt, v//vn or v/vt/vn, fan-triangulated.
    bool Face(const char *p, const char *e, int line) {
        face.clear();
        for (std::string_view tok = NextToken(p, e); !tok.empty(); tok = NextToken(p, e)) {
            size_t s1 = tok.find('/');
            std::string_view vs = tok.substr(0, s1), ts, ns;
            if (s1 != std::string_view::npos) {
                std::string_view rest = tok.substr(s1 + 1);
                size_t s2 = rest.find('/');
                ts = rest.substr(0, s2);
                if (s2 != std::string_view::npos) {
                    ns = rest.substr(s2 + 1);
                    if (ns.empty() || ns.find('/') != std::string_view::npos) {
                        problem = "malformed face corner " + Quote(tok);
                        return false;
                    }
                }
            }
            int v, vt = -1, vn = -1;
            if (!Resolve(vs, int(positions.size()), 0, line, v)) return false;
            if (wantUvs && !ts.empty() && !Resolve(ts, int(fileUvs.size()), 1, line, vt)) return false;
            if (wantNormals && !ns.empty() && !Resolve(ns, int(fileNormals.size()), 2, line, vn))
                return false;
            // an unwanted attribute is still checked for being a number, so garbage is not accepted
            int dummy;
            if ((!wantUvs && !ts.empty() && !ParseInt(ts, dummy)) ||
                (!wantNormals && !ns.empty() && !ParseInt(ns, dummy))) {
                problem = "malformed face corner " + Quote(tok);
                return false;
            }
            face.push_back(Vertex(v, vt, vn));
        }
        if (face.size() < 3) {
            problem = "face with " + std::to_string(face.size()) + " corner" + (face.size() == 1 ? "" : "s") +
                      " (needs at least 3)";
            return false;
        }
        for (size_t i = 1; i + 1 < face.size(); i++) triangles.push_back(int3(face[0], face[i], face[i + 1]));
        nFaces++;
        return true;
    }

    // Parses up to n floats of a v/vt/vn line into out; at least `need` must be present.
    bool Floats(const char *p, const char *e, float *out, int need, int n) {
        for (int i = 0; i < n; i++) {
            std::string_view tok = NextToken(p, e);
            if (tok.empty()) {
                if (i >= need) return true;
                problem = "expected " + std::to_string(need) + " numbers, found " + std::to_string(i);
                return false;
            }
            if (!ParseFloat(tok, out[i], problem)) return false;
        }
        return true;  // further numbers (w, vertex colours) are ignored
    }

    // Starts a named range (group or material) at the current triangle, closing the previous one.
    void StartRange(std::vector<ObjRange> &ranges, std::string_view name) {
        if (!ranges.empty()) ranges.back().count = int(triangles.size()) - ranges.back().start;
        if (!ranges.empty() && ranges.back().count == 0) ranges.pop_back();
        ranges.push_back({std::string(name), int(triangles.size()), 0});
    }

    // An "mtllib" line: file names separated by blanks, "\ " standing for a space within a name.
    void Mtllib(std::string_view rest) {
        std::string name;
        for (size_t i = 0; i <= rest.size(); i++) {
            if (i == rest.size() || IsBlank(rest[i])) {
                if (!name.empty()) info->mtllibs.push_back(name);
                name.clear();
            } else if (rest[i] == '\\' && i + 1 < rest.size() && rest[i + 1] == ' ') {
                name += ' ', i++;
            } else {
                name += rest[i];
            }
        }
    }

    // Parses the text [data, data + size) line by line.
    bool Parse(const char *data, size_t size) {
        const char *p = data, *end = data + size;
        for (int line = 1; p < end; line++) {
            const char *eol = static_cast<const char *>(std::memchr(p, '\n', size_t(end - p)));
            if (!eol) eol = end;
            const char *e = eol, *next = eol < end ? eol + 1 : end;
            std::string_view key = NextToken(p, e);
            bool ok = true;
            if (key.empty() || key[0] == '#') {
            } else if (key == "v") {
                float f[3];
                ok = Floats(p, e, f, 3, 3);
                if (ok) positions.push_back(vec3(f));
            } else if (key == "f") {
                ok = Face(p, e, line);
            } else if (key == "vt") {
                float f[2] = {0, 0};
                ok = Floats(p, e, f, 1, 2);
                if (ok) fileUvs.push_back(vec2(f));
            } else if (key == "vn") {
                float f[3];
                ok = Floats(p, e, f, 3, 3);
                if (ok) fileNormals.push_back(vec3(f));
            } else if (info) {
                if (key == "g")
                    StartRange(info->groups, RestOfLine(p, e));
                else if (key == "usemtl")
                    StartRange(info->materials, RestOfLine(p, e));
                else if (key == "mtllib")
                    Mtllib(RestOfLine(p, e));
                else if (key == "l")
                    info->nLineStatements++;
                else if (key == "p")
                    info->nPointStatements++;
            }
            if (!ok) return Fail(error, filename, line, problem);
            p = next;
        }
        if (info) {
            for (auto *ranges : {&info->groups, &info->materials}) {
                if (!ranges->empty()) ranges->back().count = int(triangles.size()) - ranges->back().start;
                if (!ranges->empty() && ranges->back().count == 0) ranges->pop_back();
            }
        }
        static const char *what[3] = {"vertex", "texture", "normal"};
        size_t counts[3] = {positions.size(), fileUvs.size(), fileNormals.size()};
        for (int k = 0; k < 3; k++)
            if (uses[k].largest >= 0 && size_t(uses[k].largest) >= counts[k])
                return Fail(error, filename, uses[k].line,
                            std::string(what[k]) + " index " + std::to_string(uses[k].largest + 1) +
                                " out of range (the file has " + std::to_string(counts[k]) + ")");
        if (positions.empty()) return Fail(error, filename, 0, "no vertices ('v' lines): not an OBJ file?");
        return true;
    }
};

// Turns the bytes of a UTF-16 file (after its byte-order mark) into ASCII; false if any character is
// not ASCII (a mesh file has no business holding one).
bool Utf16ToAscii(FileBytes &bytes, bool bigEndian) {
    size_t n = (bytes.size - 2) / 2;
    std::unique_ptr<char[]> ascii(new char[n + 1]);
    const unsigned char *u = reinterpret_cast<const unsigned char *>(bytes.data) + 2;
    for (size_t i = 0; i < n; i++) {
        unsigned code = bigEndian ? (u[2 * i] << 8 | u[2 * i + 1]) : (u[2 * i + 1] << 8 | u[2 * i]);
        if (code > 127) return false;
        ascii[i] = char(code);
    }
    ascii[n] = 0;
    bytes.heap = std::move(ascii);
    bytes.data = bytes.heap.get();
    bytes.size = n;
    return true;
}

// ReadAsciiObj without the exception guard.
bool ReadObjUnguarded(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
                      std::vector<vec3> *normals, std::vector<vec2> *uvs, std::string *error, ObjInfo *info) {
    FileBytes bytes;
    if (!ReadWholeFile(filename, bytes, error)) return false;
    if (bytes.size == 0) return Fail(error, filename, 0, "empty file");
    const unsigned char *u = reinterpret_cast<const unsigned char *>(bytes.data);
    if (bytes.size >= 2 && ((u[0] == 0xFE && u[1] == 0xFF) || (u[0] == 0xFF && u[1] == 0xFE))) {
        if (!Utf16ToAscii(bytes, u[0] == 0xFE))
            return Fail(error, filename, 0, "UTF-16 text with non-ASCII characters is not supported");
    }
    const char *text = bytes.data;
    size_t size = bytes.size;
    if (size >= 3 && std::memcmp(text, "\xEF\xBB\xBF", 3) == 0) text += 3, size -= 3;  // UTF-8 mark
    if (const void *nul = std::memchr(text, 0, size)) {
        int line = 1 + int(std::count(text, static_cast<const char *>(nul), '\n'));
        return Fail(error, filename, line, "binary data (a NUL byte), not a text OBJ file");
    }
    ObjParser parser{filename, normals != nullptr, uvs != nullptr, info, error};
    parser.maxIndex = int(std::min<size_t>(size / 8 + 1, INT32_MAX));
    if (!parser.Parse(text, size)) return false;
    if (parser.nFaces == 0) {
        points = std::move(parser.positions);  // a point cloud: the points themselves
        return true;
    }
    size_t n = parser.keys.size();
    points.resize(n);
    for (size_t i = 0; i < n; i++) points[i] = parser.positions[parser.keys[i].v];
    bool anyNormal = false, anyUv = false;
    for (const CornerKey &k : parser.keys) anyNormal |= k.vn >= 0, anyUv |= k.vt >= 0;
    if (normals && anyNormal) {
        normals->resize(n);
        for (size_t i = 0; i < n; i++) {
            int vn = parser.keys[i].vn;
            (*normals)[i] = vn >= 0 ? parser.fileNormals[vn] : vec3(0, 0, 0);
        }
    }
    if (uvs && anyUv) {
        uvs->resize(n);
        for (size_t i = 0; i < n; i++) {
            int vt = parser.keys[i].vt;
            (*uvs)[i] = vt >= 0 ? parser.fileUvs[vt] : vec2(0, 0);
        }
    }
    triangles = std::move(parser.triangles);
    return true;
}

// Runs a reader, turning any exception (out of memory, above all) into a false return, and clearing
// the outputs on failure so a caller never sees half a mesh.
template <class Body, class Clear>
bool Guarded(const std::string &filename, std::string *error, Body body, Clear clear) {
    bool ok = false;
    try {
        ok = body();
    } catch (const std::bad_alloc &) {
        ok = Fail(error, filename, 0, "out of memory");
    } catch (const std::exception &e) {
        ok = Fail(error, filename, 0, e.what());
    } catch (...) {
        ok = Fail(error, filename, 0, "unexpected error");
    }
    if (!ok) clear();
    return ok;
}

}  // namespace

// ---------------------------------------------------------------- public: STL

// Reads an ASCII or binary STL as triangle triplets with per-vertex facet normals.
bool ReadSTL(const std::string &filename, std::vector<vec3> &points, std::vector<vec3> &normals,
             std::string *error) {
    points.clear();
    normals.clear();
    return Guarded(
        filename, error,
        [&] {
            FileBytes bytes;
            if (!ReadWholeFile(filename, bytes, error)) return false;
            if (bytes.size == 0) return Fail(error, filename, 0, "empty file");
            const char *d = bytes.data;
            uint32_t n = 0;
            uint64_t expected = 0;
            if (bytes.size >= 84) {
                std::memcpy(&n, d + 80, 4);
                expected = 84 + 50 * uint64_t(n);
            }
            // the size test comes first: binary headers often begin with "solid" as well
            if (bytes.size >= 84 && expected == bytes.size) {
                if (n == 0) return Fail(error, filename, 0, "binary STL with no triangles");
                return ParseBinarySTL(bytes, n, filename, points, normals, error);
            }
            const char *s = d;
            while (s < d + bytes.size && (IsBlank(*s) || *s == '\n')) s++;
            bool ascii = size_t(d + bytes.size - s) >= 5 && std::memcmp(s, "solid", 5) == 0 &&
                         !std::memchr(d, 0, bytes.size);
            if (ascii) {
                if (!ParseAsciiSTL(bytes, filename, points, normals, error)) return false;
                if (points.empty()) return Fail(error, filename, 0, "ASCII STL with no facets");
                return true;
            }
            if (bytes.size < 84)
                return Fail(error, filename, 0, "too short for binary STL and not ASCII STL");
            return Fail(error, filename, 0,
                        "not ASCII STL, and not binary either: the header says " + std::to_string(n) +
                            " triangles, which needs " + std::to_string(expected) +
                            " bytes, but the file has " + std::to_string(bytes.size));
        },
        [&] { points.clear(), normals.clear(); });
}

// Reads an STL as an indexed mesh with identical points welded.
bool ReadSTL(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
             std::string *error) {
    triangles.clear();
    return Guarded(
        filename, error,
        [&] {
            std::vector<vec3> normals;
            if (!ReadSTL(filename, points, normals, error)) return false;
            std::vector<int> remap;
            std::vector<vec3> distinct(WeldPoints(points, remap));
            for (size_t i = 0; i < remap.size(); i++) distinct[remap[i]] = points[i];
            points.swap(distinct);
            triangles.resize(remap.size() / 3);
            for (size_t t = 0; t < triangles.size(); t++)
                triangles[t] = int3(remap[3 * t], remap[3 * t + 1], remap[3 * t + 2]);
            return true;
        },
        [&] { points.clear(), triangles.clear(); });
}

// Writes an indexed mesh as binary or ASCII STL.
bool WriteSTL(const std::string &filename, const std::vector<vec3> &points,
              const std::vector<int3> &triangles, bool binary, std::string *error) {
    return Guarded(
        filename, error,
        [&] {
            int n = int(points.size());
            for (const int3 &t : triangles)
                for (int k = 0; k < 3; k++)
                    if (t[k] < 0 || t[k] >= n) return Fail(error, filename, 0, "triangle index out of range");
            std::string out;
            if (binary) {
                out.assign(84, '\0');
                std::memcpy(out.data(), "binary STL written by abinitio", 30);
                uint32_t count = uint32_t(triangles.size());
                std::memcpy(out.data() + 80, &count, 4);
                out.resize(84 + 50 * size_t(count));
                char *rec = out.data() + 84;
                for (const int3 &t : triangles) {
                    vec3 v[4] = {TriangleNormal(points[t.i1], points[t.i2], points[t.i3]), points[t.i1],
                                 points[t.i2], points[t.i3]};
                    std::memcpy(rec, v, 48);
                    rec[48] = rec[49] = 0;
                    rec += 50;
                }
            } else {
                out = "solid abinitio\n";
                auto append3 = [&](const char *prefix, const vec3 &v) {
                    out += prefix;
                    for (int k = 0; k < 3; k++) out += ' ', AppendFloat(out, v[k]);
                    out += '\n';
                };
                for (const int3 &t : triangles) {
                    append3("facet normal", TriangleNormal(points[t.i1], points[t.i2], points[t.i3]));
                    out += "outer loop\n";
                    for (int k = 0; k < 3; k++) append3("vertex", points[t[k]]);
                    out += "endloop\nendfacet\n";
                }
                out += "endsolid abinitio\n";
            }
            return WriteFileAtomically(filename, out, error);
        },
        [] {});
}

// ---------------------------------------------------------------- public: OBJ

// Reads an ASCII OBJ into shared vertices and triangles (see MeshIO.h for the rules).
bool ReadAsciiObj(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
                  std::vector<vec3> *normals, std::vector<vec2> *uvs, std::string *error, ObjInfo *info) {
    auto clear = [&] {
        points.clear(), triangles.clear();
        if (normals) normals->clear();
        if (uvs) uvs->clear();
        if (info) *info = ObjInfo();
    };
    clear();
    return Guarded(
        filename, error,
        [&] { return ReadObjUnguarded(filename, points, triangles, normals, uvs, error, info); }, clear);
}

// Reads an ASCII OBJ into a MeshData.
bool ReadAsciiObj(const std::string &filename, MeshData &mesh, std::string *error, ObjInfo *info) {
    return ReadAsciiObj(filename, mesh.points, mesh.triangles, &mesh.normals, &mesh.uvs, error, info);
}

// Writes an indexed mesh as OBJ; every array is indexed alike, so corners are "i", "i//i", "i/i" or "i/i/i".
bool WriteAsciiObj(const std::string &filename, const std::vector<vec3> &points,
                   const std::vector<int3> &triangles, const std::vector<vec3> *normals,
                   const std::vector<vec2> *uvs, std::string *error) {
    return Guarded(
        filename, error,
        [&] {
            size_t n = points.size();
            bool hasN = normals && !normals->empty(), hasT = uvs && !uvs->empty();
            if ((hasN && normals->size() != n) || (hasT && uvs->size() != n))
                return Fail(error, filename, 0, "normals and uvs must have one entry per point");
            for (const int3 &t : triangles)
                for (int k = 0; k < 3; k++)
                    if (t[k] < 0 || size_t(t[k]) >= n)
                        return Fail(error, filename, 0, "triangle index out of range");
            std::string out = "# written by abinitio\n";
            out.reserve(n * 40 + triangles.size() * 30);
            for (const vec3 &p : points) {
                out += 'v';
                for (int k = 0; k < 3; k++) out += ' ', AppendFloat(out, p[k]);
                out += '\n';
            }
            if (hasT)
                for (const vec2 &t : *uvs) {
                    out += "vt ", AppendFloat(out, t.x), out += ' ', AppendFloat(out, t.y), out += '\n';
                }
            if (hasN)
                for (const vec3 &v : *normals) {
                    out += "vn";
                    for (int k = 0; k < 3; k++) out += ' ', AppendFloat(out, v[k]);
                    out += '\n';
                }
            char buf[16];
            auto index = [&](int i) { out.append(buf, std::to_chars(buf, buf + sizeof(buf), i + 1).ptr); };
            for (const int3 &t : triangles) {
                out += 'f';
                for (int k = 0; k < 3; k++) {
                    out += ' ', index(t[k]);
                    if (hasT || hasN) out += '/';
                    if (hasT) index(t[k]);
                    if (hasN) out += '/', index(t[k]);
                }
                out += '\n';
            }
            return WriteFileAtomically(filename, out, error);
        },
        [] {});
}

// Writes a MeshData as OBJ.
bool WriteAsciiObj(const std::string &filename, const MeshData &mesh, std::string *error) {
    const std::vector<vec3> *n = mesh.normals.size() == mesh.points.size() ? &mesh.normals : nullptr;
    const std::vector<vec2> *t = mesh.uvs.size() == mesh.points.size() ? &mesh.uvs : nullptr;
    return WriteAsciiObj(filename, mesh.points, mesh.triangles, n, t, error);
}

}  // namespace abinitio
