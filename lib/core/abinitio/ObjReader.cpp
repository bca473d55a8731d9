// ObjReader.cpp: the single-pass OBJ reader. The file is read in pieces that end at a line end; each
// line is scanned once, numbers are parsed in place (ParseNumber.h, with std::from_chars behind it for
// rare forms and for the error messages), and corners are de-duplicated with a flat hash table.
// Arrays are reserved from an estimate made by sampling the file, so they are never grown by copying.
#include "abinitio/ObjReader.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "abinitio/MeshFile.h"
#include "abinitio/ParseNumber.h"
#include "abinitio/Polygon.h"

namespace abinitio {

namespace {

// The bytes after the text that the number parsers may read (ParseNumber.h).
constexpr size_t kPadding = 16;

// One distinct corner triplet: 0-based v, vt, vn (-1 when absent or not wanted).
struct CornerKey {
    int v, vt, vn;
};

// The distinct corner triplets, numbered in order of first sight. An open-addressing table (linear
// probing, at most half full) holds vertex numbers; the triplets themselves are in keys, in order.
// A triplet's first slot follows its point's index, so the table is walked in the order faces refer
// to points, mostly near the slots just used: a scattering hash would make nearly every look-up a
// cache miss. Should one point hold so many triplets that a probe runs long, the table switches to a
// scattering hash for good.
class VertexTable {
public:
    std::vector<CornerKey> keys;

    // Makes room for n vertices of about `points` points without growing (n is an estimate with a
    // margin, so a table of 1.5 n slots, rounded up to a power of two, is seldom more than half full).
    void Reserve(size_t n, size_t points) {
        ReserveLarge(keys, n);
        largestPoint = std::max<size_t>(points, 1) - 1;
        Rehash(n + n / 2);
    }

    // The vertex of triplet (v, vt, vn), made on first sight.
    int Vertex(int v, int vt, int vn) {
        if (keys.size() * 2 >= slots.size()) Rehash(slots.size() * 2);
        largestPoint = std::max(largestPoint, size_t(v));
        int probes = 0;
        for (size_t s = Home(v, vt, vn);; s = (s + 1) & mask) {
            int k = slots[s];
            if (k < 0) {
                slots[s] = int(keys.size());
                keys.push_back({v, vt, vn});
                return slots[s];
            }
            const CornerKey &key = keys[size_t(k)];
            if (key.v == v && key.vt == vt && key.vn == vn) return k;
            if (++probes == 64 && !scatter) {
                scatter = true;
                Rehash(slots.size(), true);
                return Vertex(v, vt, vn);
            }
        }
    }

    // Frees the table (the keys stay).
    void Release() { std::vector<int>().swap(slots); }

private:
    std::vector<int> slots;  // vertex number, or -1 for an empty slot
    size_t mask = 0, largestPoint = 0;
    uint64_t scale = 0;  // slots per point, times 2^16
    int shift = 64;
    bool scatter = false;

    // The first slot to probe: the point's share of the table, or a multiplicative hash of the triplet.
    size_t Home(int v, int vt, int vn) const {
        if (!scatter) return size_t((uint64_t(uint32_t(v)) * scale) >> 16) & mask;
        uint64_t h = (uint64_t(uint32_t(v)) | uint64_t(uint32_t(vt)) << 32) * 0x9E3779B97F4A7C15ull;
        h ^= uint64_t(uint32_t(vn)) * 0xC2B2AE3D27D4EB4Full;
        return size_t((h * 0xFF51AFD7ED558CCDull) >> shift);
    }

    // Makes the table at least `capacity` slots (a power of two) and re-enters every vertex.
    void Rehash(size_t capacity, bool always = false) {
        size_t n = 16;
        int bits = 4;
        while (n < capacity) n *= 2, bits++;
        if (n <= slots.size() && !always) return;
        shift = 64 - bits, mask = n - 1;
        scale = (uint64_t(n) << 16) / (largestPoint + 1);
        std::vector<int> fresh;
        ReserveLarge(fresh, n);
        fresh.assign(n, -1);
        slots.swap(fresh);
        for (size_t k = 0; k < keys.size(); k++) {
            size_t s = Home(keys[k].v, keys[k].vt, keys[k].vn);
            while (slots[s] >= 0) s = (s + 1) & mask;
            slots[s] = int(k);
        }
    }
};

// The largest index of one kind seen beyond the elements defined so far, and the line of its first
// use: a positive index may refer to an element defined further down, so range is judged at the end.
struct IndexUse {
    int largest = -1, line = 0;
};

// How many elements of each kind a file holds, estimated.
struct ObjCounts {
    size_t v = 0, vt = 0, vn = 0, triangles = 0;
};

// Estimates the counts of a large file from samples of 4 KB spread evenly over it (each counted from
// its first whole line; one for every 64 KB, at most 256), with a margin: reserving that much is free,
// since memory never touched costs nothing, while growing an array copies it into fresh memory.
ObjCounts EstimateCounts(int fd, size_t size) {
    const int samples = int(std::clamp<size_t>(size >> 16, 16, 256));
    char buf[4096];
    double v = 0, vt = 0, vn = 0, triangles = 0, sampled = 0;
    for (int s = 0; s < samples; s++) {
        ssize_t got = pread(fd, buf, sizeof(buf), off_t(size / size_t(samples) * size_t(s)));
        if (got <= 0) continue;
        const char *p = buf, *end = buf + got;
        if (s > 0 && !(p = static_cast<const char *>(std::memchr(p, '\n', size_t(end - p))))) continue;
        p += s > 0;
        const char *last = static_cast<const char *>(memrchr(p, '\n', size_t(end - p)));
        if (!last) continue;
        sampled += double(last + 1 - p);
        while (p <= last) {
            const char *eol = static_cast<const char *>(std::memchr(p, '\n', size_t(last + 1 - p)));
            while (p < eol && IsBlank(*p)) p++;
            if (eol - p >= 2 && p[0] == 'v' && IsBlank(p[1])) {
                v++;
            } else if (eol - p >= 3 && p[0] == 'v' && IsBlank(p[2])) {
                vt += p[1] == 't', vn += p[1] == 'n';
            } else if (eol - p >= 2 && p[0] == 'f' && IsBlank(p[1])) {
                int corners = 0;
                for (const char *q = p + 1; q < eol; q++) corners += IsBlank(q[-1]) && !IsBlank(*q);
                triangles += std::max(corners - 2, 1);
            }
            p = eol + 1;
        }
    }
    if (sampled == 0) return {};
    double scale = 1.15 * double(size) / sampled;
    auto estimate = [&](double n) { return size_t(n * scale) + 64; };
    return {estimate(v), estimate(vt), estimate(vn), estimate(triangles)};
}

// The OBJ parser's state. Piece parses whole lines as the file arrives; Finish checks what can only be
// judged at the end.
struct ObjParser {
    const std::string &filename;
    bool wantNormals, wantUvs;
    ObjInfo *info;
    std::string *error;

    std::vector<vec3> positions, fileNormals;
    std::vector<vec2> fileUvs;
    int counts[3] = {0, 0, 0};  // v, vt and vn lines so far, parsed or (vt, vn not wanted) only counted
    VertexTable table;
    std::vector<int3> triangles;
    std::vector<int> face, facePoints;  // the current face's vertices and (polygons only) points, reused
    IndexUse uses[3];                   // v, vt, vn
    int maxIndex = 0;  // no file of this size can define more elements (a "v" line takes 8 bytes)
    int nFaces = 0;
    int line = 0;  // the line being parsed
    std::string problem;

    // Resolves one index token against count elements so far, 1-based or negative (relative), with
    // the messages of every way it can be wrong.
    bool Resolve(std::string_view token, int kind, int &index) {
        static const char *names[3] = {"vertex", "texture", "normal"};
        int i, count = counts[kind];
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
            // refused at once: no file this small holds that many
            problem = std::string(names[kind]) + " index " + std::to_string(i) + " out of range";
            return false;
        }
        if (index >= count && index > uses[kind].largest) uses[kind] = {index, line};
        return true;
    }

    // Resolve for an index already parsed; false (and no message) for anything Resolve must word.
    bool ResolveFast(int i, int kind, int &index) {
        int count = counts[kind];
        if (i > 0) {
            index = i - 1;
            if (index < count) return true;
            if (kind == 0 && index > maxIndex) return false;
            if (index > uses[kind].largest) uses[kind] = {index, line};
            return true;
        }
        index = count + i;
        return i < 0 && index >= 0;
    }

    // A corner of the common forms v, v/vt, v//vn, v/vt/vn with plain indices, read at p and resolved;
    // false for anything else, which SlowCorner then reads or words. An attribute not wanted is only
    // checked for digits: nothing is parsed that was not asked for.
    bool FastCorner(const char *&p, int &v, int &vt, int &vn) {
        int i;
        const char *q = ParseIntFast(p, i);
        if (!q || !ResolveFast(i, 0, v)) return false;
        if (*q == '/') {
            q++;
            if (*q != '/') {
                if (!(q = ParseIntFast(q, i)) || (wantUvs && !ResolveFast(i, 1, vt))) return false;
            }
            if (*q == '/') {
                if (!(q = ParseIntFast(q + 1, i)) || (wantNormals && !ResolveFast(i, 2, vn))) return false;
            }
        }
        if (!IsBlank(*q) && *q != '\n') return false;
        p = q;
        return true;
    }

    // One corner token of any form, or the message saying what is wrong with it.
    bool SlowCorner(std::string_view tok, int &v, int &vt, int &vn) {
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
        vt = vn = -1;
        if (!Resolve(vs, 0, v)) return false;
        if (wantUvs && !ts.empty() && !Resolve(ts, 1, vt)) return false;
        if (wantNormals && !ns.empty() && !Resolve(ns, 2, vn)) return false;
        // an unwanted attribute is still checked for being a number, so garbage is not accepted
        int dummy;
        if ((!wantUvs && !ts.empty() && !ParseInt(ts, dummy)) ||
            (!wantNormals && !ns.empty() && !ParseInt(ns, dummy))) {
            problem = "malformed face corner " + Quote(tok);
            return false;
        }
        return true;
    }

    // An "f" line after its key: corners until the line end, triangulated; p ends past the newline.
    bool Face(const char *&p) {
        face.clear();
        for (;;) {
            while (IsBlank(*p)) p++;
            if (*p == '\n') break;
            int v, vt = -1, vn = -1;
            if (!FastCorner(p, v, vt, vn)) {
                const char *b = p;
                while (!IsBlank(*p) && *p != '\n') p++;
                if (!SlowCorner(std::string_view(b, size_t(p - b)), v, vt, vn)) return false;
            }
            face.push_back(table.Vertex(v, vt, vn));
        }
        p++;
        int n = int(face.size());
        if (n < 3) {
            problem =
                "face with " + std::to_string(n) + " corner" + (n == 1 ? "" : "s") + " (needs at least 3)";
            return false;
        }
        if (n == 3) {
            triangles.push_back(int3(face[0], face[1], face[2]));
        } else {
            facePoints.clear();
            for (int k : face) facePoints.push_back(table.keys[size_t(k)].v);
            TriangulateFace(face.data(), facePoints.data(), n, positions, triangles);
        }
        nFaces++;
        return true;
    }

    // Up to n floats of a v/vt/vn line after its key into out, at least `need` of them; p ends past
    // the newline (further numbers, such as w or vertex colours, are skipped).
    bool Floats(const char *&p, float *out, int need, int n) {
        for (int i = 0; i < n; i++) {
            while (IsBlank(*p)) p++;
            if (*p == '\n') {
                if (i >= need) break;
                problem = "expected " + std::to_string(need) + " numbers, found " + std::to_string(i);
                return false;
            }
            const char *q = ParseFloatFast(p, out[i]);
            if (q && (IsBlank(*q) || *q == '\n')) {
                p = q;
                continue;
            }
            const char *b = p;
            while (!IsBlank(*p) && *p != '\n') p++;
            if (!ParseFloat(std::string_view(b, size_t(p - b)), out[i], problem)) return false;
        }
        return SkipLine(p);
    }

    // Moves p past the rest of the line; false (binary data) if the part skipped holds a NUL byte.
    bool SkipLine(const char *&p) {
        while (IsBlank(*p)) p++;
        const char *eol = p;
        if (*p != '\n') {
            eol = static_cast<const char *>(::rawmemchr(p, '\n'));
            if (std::memchr(p, 0, size_t(eol - p))) return BinaryData();
        }
        p = eol + 1;
        return true;
    }

    // Words a NUL byte in the text.
    bool BinaryData() {
        problem = "binary data (a NUL byte), not a text OBJ file";
        return false;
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

    // A statement other than v, vt, vn and f (its key at [key, p)): recorded in info when wanted.
    bool Other(std::string_view key, const char *&p) {
        const char *b = p;
        p = key.data();  // the key too is checked for NUL bytes
        if (!SkipLine(p)) return false;
        if (!info) return true;
        std::string_view rest = RestOfLine(b, p - 1);
        if (key == "g")
            StartRange(info->groups, rest);
        else if (key == "usemtl")
            StartRange(info->materials, rest);
        else if (key == "mtllib")
            Mtllib(rest);
        else if (key == "l")
            info->nLineStatements++;
        else if (key == "p")
            info->nPointStatements++;
        return true;
    }

    // One line at p (the text holds a newline at or after it); p ends at the next line.
    bool Line(const char *&p) {
        while (IsBlank(*p)) p++;
        const char *key = p;
        while (!IsBlank(*p) && *p != '\n') p++;
        size_t n = size_t(p - key);
        float f[3] = {0, 0, 0};
        if (n == 1 && key[0] == 'v') {
            if (!Floats(p, f, 3, 3)) return false;
            positions.push_back(vec3(f));
            counts[0]++;
        } else if (n == 1 && key[0] == 'f') {
            return Face(p);
        } else if (n == 2 && key[0] == 'v' && (key[1] == 't' || key[1] == 'n')) {
            bool uv = key[1] == 't';
            counts[uv ? 1 : 2]++;
            if (!(uv ? wantUvs : wantNormals)) return SkipLine(p);  // counted for relative indices only
            if (!Floats(p, f, uv ? 1 : 3, uv ? 2 : 3)) return false;
            if (uv)
                fileUvs.push_back(vec2(f));
            else
                fileNormals.push_back(vec3(f));
        } else if (n == 0 || key[0] == '#') {
            p = key;
            return SkipLine(p);
        } else {
            return Other(std::string_view(key, n), p);
        }
        return true;
    }

    // Parses the whole lines [p, end) (end[-1] is a newline).
    bool Piece(const char *p, const char *end) {
        while (p < end) {
            line++;
            const char *start = p;
            if (!Line(p)) {
                const char *eol = static_cast<const char *>(::rawmemchr(start, '\n'));
                if (std::memchr(start, 0, size_t(eol - start))) BinaryData();
                return Fail(error, filename, line, problem);
            }
        }
        return true;
    }

    // Closes the ranges and judges the indices that pointed ahead.
    bool Finish() {
        if (info) {
            for (auto *ranges : {&info->groups, &info->materials}) {
                if (!ranges->empty()) ranges->back().count = int(triangles.size()) - ranges->back().start;
                if (!ranges->empty() && ranges->back().count == 0) ranges->pop_back();
            }
        }
        static const char *what[3] = {"vertex", "texture", "normal"};
        for (int k = 0; k < 3; k++)
            if (uses[k].largest >= 0 && uses[k].largest >= counts[k])
                return Fail(error, filename, uses[k].line,
                            std::string(what[k]) + " index " + std::to_string(uses[k].largest + 1) +
                                " out of range (the file has " + std::to_string(counts[k]) + ")");
        if (positions.empty()) return Fail(error, filename, 0, "no vertices ('v' lines): not an OBJ file?");
        return true;
    }

    // Reserves every array for the estimated counts.
    void Reserve(const ObjCounts &c) {
        ReserveLarge(positions, c.v);
        if (wantUvs) ReserveLarge(fileUvs, c.vt);
        if (wantNormals) ReserveLarge(fileNormals, c.vn);
        ReserveLarge(triangles, c.triangles);
        table.Reserve(std::max({c.v, wantUvs ? c.vt : 0, wantNormals ? c.vn : 0}), c.v);
    }
};

// Turns UTF-16 text (after its byte-order mark) into ASCII; false if any character is not ASCII (a
// mesh file has no business holding one).
bool Utf16ToAscii(const char *data, size_t size, bool bigEndian, std::vector<char> &ascii) {
    size_t n = (size - 2) / 2;
    ascii.resize(n);
    const unsigned char *u = reinterpret_cast<const unsigned char *>(data) + 2;
    for (size_t i = 0; i < n; i++) {
        unsigned code = bigEndian ? (u[2 * i] << 8 | u[2 * i + 1]) : (u[2 * i + 1] << 8 | u[2 * i]);
        if (code > 127) return false;
        ascii[i] = char(code);
    }
    return true;
}

// Feeds the parser a UTF-16 file, transcoded whole (such files are small: nobody writes them on purpose).
bool ParseUtf16(const std::string &filename, ObjParser &parser, std::string *error) {
    FileBytes bytes;
    if (!ReadWholeFile(filename, bytes, error)) return false;
    std::vector<char> text;
    if (!Utf16ToAscii(bytes.data, bytes.size, (unsigned char)bytes.data[0] == 0xFE, text))
        return Fail(error, filename, 0, "UTF-16 text with non-ASCII characters is not supported");
    if (text.empty() || text.back() != '\n') text.push_back('\n');
    size_t n = text.size();
    text.resize(n + kPadding);
    return parser.Piece(text.data(), text.data() + n);
}

// Feeds the parser the open file fd of `size` bytes in pieces ending at a line end.
bool ParsePieces(int fd, size_t size, size_t pieceBytes, ObjParser &parser, const std::string &filename,
                 std::string *error) {
    size_t capacity = std::max<size_t>(std::min(pieceBytes, size), 1);
    // + 1: room for a newline after the last line; zeroed, as the padding is read (ParseNumber.h)
    std::unique_ptr<char[]> buf(new char[capacity + 1 + kPadding]());
    size_t have = 0;
    bool eof = false, first = true;
    for (;;) {
        while (!eof && have < capacity) {
            ssize_t got = read(fd, buf.get() + have, capacity - have);
            if (got < 0 && errno == EINTR) continue;
            if (got < 0) return Fail(error, filename, 0, std::string("read error: ") + std::strerror(errno));
            eof = got == 0;
            have += size_t(got);
        }
        if (first && have >= 3 && std::memcmp(buf.get(), "\xEF\xBB\xBF", 3) == 0)  // a UTF-8 mark
            std::memmove(buf.get(), buf.get() + 3, have -= 3);
        first = false;
        if (have == 0) return true;
        size_t take = have;
        if (eof) {
            if (buf[have - 1] != '\n') buf[have++] = '\n', take++;
        } else {
            const char *last = static_cast<const char *>(memrchr(buf.get(), '\n', have));
            if (!last) {  // a line longer than the piece: a bigger piece
                std::unique_ptr<char[]> bigger(new char[2 * capacity + 1 + kPadding]());
                std::memcpy(bigger.get(), buf.get(), have);
                buf.swap(bigger), capacity *= 2;
                continue;
            }
            take = size_t(last - buf.get()) + 1;
        }
        if (!parser.Piece(buf.get(), buf.get() + take)) return false;
        std::memmove(buf.get(), buf.get() + take, have - take);
        have -= take;
        if (eof && have == 0) return true;
    }
}

// Reads and parses the file into the parser.
bool ParseFile(const std::string &filename, ObjParser &parser, size_t pieceBytes, std::string *error) {
    int fd = -1;
    size_t size = 0;
    if (!OpenForReading(filename, fd, size, error)) return false;
    std::unique_ptr<int, void (*)(int *)> closer(&fd, [](int *f) { close(*f); });
    if (size == 0) return Fail(error, filename, 0, "empty file");
    parser.maxIndex = int(std::min<size_t>(size / 8 + 1, INT32_MAX));
    unsigned char mark[2] = {0, 0};
    if (size >= 2 && pread(fd, mark, 2, 0) == 2 &&
        ((mark[0] == 0xFE && mark[1] == 0xFF) || (mark[0] == 0xFF && mark[1] == 0xFE)))
        return ParseUtf16(filename, parser, error) && parser.Finish();
    if (size > 4 * pieceBytes && size > (1u << 20)) parser.Reserve(EstimateCounts(fd, size));
    return ParsePieces(fd, size, pieceBytes, parser, filename, error) && parser.Finish();
}

// Fills the outputs from a parsed file: one vertex per distinct triplet.
void Output(ObjParser &parser, std::vector<vec3> &points, std::vector<int3> &triangles,
            std::vector<vec3> *normals, std::vector<vec2> *uvs) {
    if (parser.nFaces == 0) {
        points = std::move(parser.positions);  // a point cloud: the points themselves
        return;
    }
    parser.table.Release();
    const std::vector<CornerKey> &keys = parser.table.keys;
    size_t n = keys.size();
    ReserveLarge(points, n);
    for (const CornerKey &k : keys) points.push_back(parser.positions[size_t(k.v)]);
    bool anyNormal = false, anyUv = false;
    for (const CornerKey &k : keys) anyNormal |= k.vn >= 0, anyUv |= k.vt >= 0;
    if (normals && anyNormal) {
        ReserveLarge(*normals, n);
        for (const CornerKey &k : keys)
            normals->push_back(k.vn >= 0 ? parser.fileNormals[size_t(k.vn)] : vec3());
    }
    if (uvs && anyUv) {
        ReserveLarge(*uvs, n);
        for (const CornerKey &k : keys) uvs->push_back(k.vt >= 0 ? parser.fileUvs[size_t(k.vt)] : vec2());
    }
    triangles = std::move(parser.triangles);
}

}  // namespace

// The polygon split by TriangulatePolygon (a fan when convex, else ear clipping in its plane); a fan
// when a corner's point is defined after the face, so its position is not known yet.
void TriangulateFace(const int *vertices, const int *points, int n, const std::vector<vec3> &positions,
                     std::vector<int3> &triangles) {
    if (std::any_of(points, points + n, [&](int p) { return p < 0 || size_t(p) >= positions.size(); })) {
        for (int i = 1; i + 1 < n; i++) triangles.push_back(int3(vertices[0], vertices[i], vertices[i + 1]));
        return;
    }
    // the corners' own positions, so the triangles come back as corner numbers (a point may be a
    // corner twice, as at a keyhole's bridge); reused between faces
    thread_local std::vector<vec3> corners;
    thread_local std::vector<int> ring;
    corners.resize(size_t(n)), ring.resize(size_t(n));
    for (int i = 0; i < n; i++) corners[size_t(i)] = positions[size_t(points[i])], ring[size_t(i)] = i;
    for (int3 t : TriangulatePolygon(corners, ring))
        triangles.push_back(int3(vertices[t.i1], vertices[t.i2], vertices[t.i3]));
}

// Parses the file in pieces, then builds the outputs; on failure the outputs are left empty.
bool ReadObjInPieces(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
                     std::vector<vec3> *normals, std::vector<vec2> *uvs, std::string *error, ObjInfo *info,
                     size_t pieceBytes) {
    auto clear = [&] {
        points.clear(), triangles.clear();
        if (normals) normals->clear();
        if (uvs) uvs->clear();
        if (info) *info = ObjInfo();
    };
    clear();
    return Guarded(
        filename, error,
        [&] {
            ObjParser parser{filename, normals != nullptr, uvs != nullptr, info, error};
            if (!ParseFile(filename, parser, pieceBytes, error)) return false;
            Output(parser, points, triangles, normals, uvs);
            return true;
        },
        clear);
}

}  // namespace abinitio
