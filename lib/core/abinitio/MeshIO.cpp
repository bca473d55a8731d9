// MeshIO.cpp: the STL reader and writer and the OBJ writer; the OBJ reader is ObjReader.cpp. Binary
// STL is read in pieces straight into the output arrays; welding, when asked for, hashes the 12 bytes
// of each point into a flat table as the file is read.
#include "abinitio/MeshIO.h"

#include <unistd.h>

#include <atomic>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>

#include "abinitio/MeshBasics.h"
#include "abinitio/MeshFile.h"
#include "abinitio/ObjReader.h"

namespace abinitio {

namespace {

static_assert(std::endian::native == std::endian::little, "binary STL is read with memcpy");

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

// ---------------------------------------------------------------- STL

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

// Reads exactly `bytes` bytes at `offset`; false on an error or a short file.
bool ReadAt(int fd, char *to, size_t bytes, uint64_t offset) {
    while (bytes > 0) {
        ssize_t got = pread(fd, to, bytes, off_t(offset));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) return false;
        to += got, bytes -= size_t(got), offset += uint64_t(got);
    }
    return true;
}

// An open STL file and what its size says it is.
struct StlFile {
    int fd = -1;
    size_t size = 0;
    uint32_t n = 0;  // the binary header's triangle count
    bool binary = false;
    StlFile() = default;
    StlFile(const StlFile &) = delete;
    ~StlFile() {
        if (fd >= 0) close(fd);
    }
};

// Opens an STL file and tells binary from ASCII by the size (84 + 50 n bytes, n from the header): the
// size test comes first, since binary headers often begin with "solid" as well.
bool OpenStl(const std::string &filename, StlFile &file, std::string *error) {
    if (!OpenForReading(filename, file.fd, file.size, error)) return false;
    if (file.size == 0) return Fail(error, filename, 0, "empty file");
    char count[4];
    if (file.size >= 84 && ReadAt(file.fd, count, 4, 80)) {
        std::memcpy(&file.n, count, 4);
        file.binary = 84 + 50 * uint64_t(file.n) == file.size;
    }
    if (file.binary && file.n == 0) return Fail(error, filename, 0, "binary STL with no triangles");
    return true;
}

// Reads a file that is not binary STL as ASCII STL, or says why it is neither.
bool ReadAsciiStl(const std::string &filename, std::vector<vec3> &points, std::vector<vec3> &normals,
                  std::string *error) {
    FileBytes bytes;
    if (!ReadWholeFile(filename, bytes, error)) return false;
    const char *d = bytes.data, *s = d;
    while (s < d + bytes.size && (IsBlank(*s) || *s == '\n')) s++;
    bool ascii =
        size_t(d + bytes.size - s) >= 5 && std::memcmp(s, "solid", 5) == 0 && !std::memchr(d, 0, bytes.size);
    if (ascii) {
        if (!ParseAsciiSTL(bytes, filename, points, normals, error)) return false;
        if (points.empty()) return Fail(error, filename, 0, "ASCII STL with no facets");
        return true;
    }
    if (bytes.size < 84) return Fail(error, filename, 0, "too short for binary STL and not ASCII STL");
    uint32_t n;
    std::memcpy(&n, d + 80, 4);
    return Fail(error, filename, 0,
                "not ASCII STL, and not binary either: the header says " + std::to_string(n) +
                    " triangles, which needs " + std::to_string(84 + 50 * uint64_t(n)) +
                    " bytes, but the file has " + std::to_string(bytes.size));
}

// Calls piece(f, m, first) for the triangles [first, first + m) of a binary STL, read in pieces that
// stay in the processor's cache: f holds 12 floats a triangle (its normal, then its 3 points). False
// with a message at the first non-finite number.
template <class Piece>
bool ForEachBinaryPiece(const StlFile &file, const std::string &filename, std::string *error, Piece piece) {
    constexpr uint32_t kPiece = 4096;  // triangles per read: 200 KB
    std::unique_ptr<char[]> buf(new char[kPiece * 50]);
    std::unique_ptr<float[]> floats(new float[kPiece * 12]);
    for (uint32_t first = 0; first < file.n; first += kPiece) {
        uint32_t m = std::min(kPiece, file.n - first);
        if (!ReadAt(file.fd, buf.get(), size_t(m) * 50, 84 + uint64_t(first) * 50))
            return Fail(error, filename, 0, std::string("read error: ") + std::strerror(errno));
        for (uint32_t i = 0; i < m; i++) {
            float *f = &floats[size_t(i) * 12];
            std::memcpy(f, buf.get() + size_t(i) * 50, 48);
            uint32_t bits[12];
            std::memcpy(bits, f, sizeof(bits));
            bool finite = true;
            for (uint32_t b : bits) finite &= (b & 0x7F800000u) != 0x7F800000u;
            if (!finite)
                return Fail(error, filename, 0,
                            "triangle " + std::to_string(first + i + 1) + " has a non-finite number");
        }
        piece(floats.get(), m, first);
    }
    return true;
}

// Identical points onto one index as they come (0 and -0 count as equal; the first one seen is kept):
// an open-addressing table (linear probing, at most half full) of point numbers, hashed on the 12 bytes
// of a point.
class PointWelder {
public:
    // Welds into points (emptied), expecting about `expected` distinct points.
    PointWelder(std::vector<vec3> &points, size_t expected) : points(points) {
        points.clear();
        Grow(expected * 2);
    }

    // The index of the point at xyz, appended to points on first sight.
    int Add(const float *xyz) {
        if (points.size() * 2 >= slots.size()) Grow(slots.size() * 2);
        return Find(xyz, Hash(xyz));
    }

    // Adds the 3 points of each of m triangles (12 floats each: a normal, then the points), appending
    // the triangles. The slots are scattered, so each look-up would wait for memory: the slots a few
    // points ahead are fetched while the current one is looked up.
    void AddTriangles(const float *f, uint32_t m, std::vector<int3> &triangles) {
        if ((points.size() + 3 * size_t(m)) * 2 >= slots.size()) Grow(2 * (points.size() + 3 * size_t(m)));
        constexpr size_t kAhead = 16;
        hashes.resize(3 * size_t(m));
        for (size_t i = 0; i < hashes.size(); i++) hashes[i] = Hash(f + 12 * (i / 3) + 3 + 3 * (i % 3));
        for (size_t i = 0; i < kAhead && i < hashes.size(); i++)
            __builtin_prefetch(&slots[hashes[i] >> shift]);
        for (uint32_t t = 0; t < m; t++) {
            int3 tri;
            for (int k = 0; k < 3; k++) {
                size_t i = 3 * size_t(t) + size_t(k);
                if (i + kAhead < hashes.size()) __builtin_prefetch(&slots[hashes[i + kAhead] >> shift]);
                tri[k] = Find(f + 12 * t + 3 + 3 * k, hashes[i]);
            }
            triangles.push_back(tri);
        }
    }

private:
    std::vector<vec3> &points;
    // per slot: the point number + 1 (0: empty) in the low 32 bits, the low 32 bits of its hash in the
    // high ones, so that a probe past other points seldom reads them
    std::vector<uint64_t> slots;
    std::vector<uint64_t> hashes;  // the hashes of AddTriangles' points, reused
    size_t mask = 0;
    int shift = 64;

    // A float's bits with -0 as +0.
    static uint32_t Bits(float f) { return std::bit_cast<uint32_t>(f + 0.0f); }

    // A multiplicative hash of the point's bits: its top bits pick the first slot, its low ones tag it.
    static uint64_t Hash(const float *xyz) {
        uint64_t h = (uint64_t(Bits(xyz[0])) | uint64_t(Bits(xyz[1])) << 32) * 0x9E3779B97F4A7C15ull;
        h ^= uint64_t(Bits(xyz[2])) * 0xC2B2AE3D27D4EB4Full;
        return h * 0xFF51AFD7ED558CCDull;
    }

    // The index of the point at xyz of hash h, appended on first sight (the table has room).
    int Find(const float *xyz, uint64_t h) {
        uint64_t tag = h << 32;
        for (size_t s = size_t(h >> shift);; s = (s + 1) & mask) {
            uint64_t slot = slots[s];
            if (slot == 0) {
                points.push_back(vec3(xyz));
                slots[s] = tag | points.size();
                return int(points.size()) - 1;
            }
            if ((slot & ~0xFFFFFFFFull) != tag) continue;
            int k = int(uint32_t(slot)) - 1;
            const vec3 &q = points[size_t(k)];
            if (Bits(q.x) == Bits(xyz[0]) && Bits(q.y) == Bits(xyz[1]) && Bits(q.z) == Bits(xyz[2])) return k;
        }
    }

    // Makes the table at least `capacity` slots (a power of two) and re-enters every point.
    void Grow(size_t capacity) {
        size_t n = 16;
        int bits = 4;
        while (n < capacity) n *= 2, bits++;
        shift = 64 - bits, mask = n - 1;
        std::vector<uint64_t> fresh;
        ReserveLarge(fresh, n);
        fresh.assign(n, 0);
        slots.swap(fresh);
        for (size_t k = 0; k < points.size(); k++) {
            uint64_t h = Hash(&points[k].x);
            size_t s = size_t(h >> shift);
            while (slots[s] != 0) s = (s + 1) & mask;
            slots[s] = (h << 32) | (k + 1);
        }
    }
};

// The STL readers' skeleton: clear() empties the outputs (again on any failure, an exception
// included); the file is opened and told binary or ASCII by its size; a binary one goes to
// fromBinary(file), which reads its pieces, and an ASCII one is parsed whole into points and facet
// normals, three a facet, for fromAscii(points, normals) to keep.
template <class Clear, class FromBinary, class FromAscii>
bool ReadStlWith(const std::string &filename, std::string *error, Clear clear, FromBinary fromBinary,
                 FromAscii fromAscii) {
    clear();
    return Guarded(
        filename, error,
        [&] {
            StlFile file;
            if (!OpenStl(filename, file, error)) return false;
            if (file.binary) return fromBinary(file);
            std::vector<vec3> points, normals;
            if (!ReadAsciiStl(filename, points, normals, error)) return false;
            fromAscii(points, normals);
            return true;
        },
        clear);
}

}  // namespace

// ---------------------------------------------------------------- public: file names

std::string FileExtension(const std::string &name) {
    size_t dot = name.find_last_of('.'), slash = name.find_last_of("/\\");
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = name.substr(dot);
    for (char &c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// ---------------------------------------------------------------- public: STL

// Reads an ASCII or binary STL as triangle triplets with per-vertex facet normals.
bool ReadSTL(const std::string &filename, std::vector<vec3> &points, std::vector<vec3> &normals,
             std::string *error) {
    return ReadStlWith(
        filename, error, [&] { points.clear(), normals.clear(); },
        [&](const StlFile &file) {
            ReserveLarge(points, size_t(file.n) * 3);
            ReserveLarge(normals, size_t(file.n) * 3);
            return ForEachBinaryPiece(file, filename, error, [&](const float *f, uint32_t m, uint32_t) {
                for (const float *end = f + 12 * size_t(m); f < end; f += 12) {
                    vec3 a(f + 3), b(f + 6), c(f + 9), n(f);
                    if (n == vec3(0, 0, 0)) n = TriangleNormal(a, b, c);
                    points.push_back(a), points.push_back(b), points.push_back(c);
                    normals.push_back(n), normals.push_back(n), normals.push_back(n);
                }
            });
        },
        [&](std::vector<vec3> &p, std::vector<vec3> &n) { points.swap(p), normals.swap(n); });
}

// Reads an STL's points only, three a facet, straight from the pieces into points.
bool ReadSTLPoints(const std::string &filename, std::vector<vec3> &points, std::string *error) {
    return ReadStlWith(
        filename, error, [&] { points.clear(); },
        [&](const StlFile &file) {
            ReserveLarge(points, size_t(file.n) * 3);
            return ForEachBinaryPiece(file, filename, error, [&](const float *f, uint32_t m, uint32_t) {
                for (const float *end = f + 12 * size_t(m); f < end; f += 12)
                    points.push_back(vec3(f + 3)), points.push_back(vec3(f + 6)),
                        points.push_back(vec3(f + 9));
            });
        },
        [&](std::vector<vec3> &p, std::vector<vec3> &) { points.swap(p); });
}

// Reads an STL as an indexed mesh with identical points welded as they are read.
bool ReadSTL(const std::string &filename, std::vector<vec3> &points, std::vector<int3> &triangles,
             std::string *error) {
    return ReadStlWith(
        filename, error, [&] { points.clear(), triangles.clear(); },
        [&](const StlFile &file) {
            // a closed mesh has about half as many points as triangles; a triangle soup three times as many
            ReserveLarge(points, size_t(file.n) * 3);
            ReserveLarge(triangles, file.n);
            PointWelder weld(points, file.n / 2 + 16);
            return ForEachBinaryPiece(file, filename, error, [&](const float *f, uint32_t m, uint32_t) {
                weld.AddTriangles(f, m, triangles);
            });
        },
        [&](std::vector<vec3> &all, std::vector<vec3> &) {
            PointWelder weld(points, all.size() / 6 + 16);
            for (size_t i = 0; i < all.size(); i += 3) {
                int a = weld.Add(&all[i].x), b = weld.Add(&all[i + 1].x);  // in order: numbered as seen
                triangles.push_back(int3(a, b, weld.Add(&all[i + 2].x)));
            }
        });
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
    return ReadObjInPieces(filename, points, triangles, normals, uvs, error, info, kObjPieceBytes);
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