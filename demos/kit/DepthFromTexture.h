// DepthFromTexture.h: a depth map paired with a texture (sec. 15.6: "paired depth and texture maps ...
// can yield convincing images"), for the bump-mapped and displaced meshes (bump-mesh, tess-mesh). The
// depth is the texture's darkness against its background colour: where the texture is that colour the
// map is flat at 0, and each darker feature (Spot's patches, eyes, hooves) rises as a plateau toward 1,
// its edges softened by a blur so that GetNormals finds slopes rather than steps.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "abinitio/Image.h"

namespace abinitio::kit {

// Rec. 601 luminance of an RGBA pixel, 0..1.
inline float Luminance(const uint8_t *p) { return (.299f * p[0] + .587f * p[1] + .114f * p[2]) / 255; }

// One box blur of radius r along rows (step 1) or columns (step width) of a width x height array.
inline void BoxBlur(std::vector<float> &v, int width, int height, int r, bool rows) {
    int n = rows ? width : height, lines = rows ? height : width;
    size_t step = rows ? 1 : size_t(width);
    std::vector<float> line(n);
    for (int l = 0; l < lines; l++) {
        float *start = v.data() + (rows ? size_t(l) * width : size_t(l));
        for (int i = 0; i < n; i++) line[i] = start[i * step];
        float sum = 0;  // the window [i - r, i + r], clamped at the ends
        for (int i = -r; i <= r; i++) sum += line[std::clamp(i, 0, n - 1)];
        for (int i = 0; i < n; i++) {
            start[i * step] = sum / float(2 * r + 1);
            sum += line[std::min(i + r + 1, n - 1)] - line[std::max(i - r, 0)];
        }
    }
}

// The depth map of texture (rows bottom-up, as Image holds them), at 1/shrink of its size (means of
// shrink x shrink texels): 0 where the texel is the colour of the texture's corner (its background),
// rising to 1 at `dark` luminance below it; blurred three times by a box of radius blur (about a
// Gaussian), then eased by smoothstep so the slopes end cleanly. (In 8 bits a long, shallow tail of the
// blur would step by one grey level every few pixels, which GetNormals turns into speckle; the smaller
// map makes each step a smaller tilt for the same reason.) Grey in red, green and blue, alpha 255.
inline Image DepthFromTexture(const Image &texture, int shrink = 2, int blur = 3, float dark = .6f) {
    int w = texture.width / shrink, h = texture.height / shrink;
    float background = Luminance(texture.At(0, 0));
    std::vector<float> depth(size_t(w) * h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            float sum = 0;
            for (int j = 0; j < shrink; j++)
                for (int i = 0; i < shrink; i++) sum += Luminance(texture.At(shrink * x + i, shrink * y + j));
            float l = sum / float(shrink * shrink);
            depth[size_t(y) * w + x] = std::clamp((background - l) / dark, 0.f, 1.f);
        }
    for (int pass = 0; pass < 3; pass++) {
        BoxBlur(depth, w, h, blur, true);
        BoxBlur(depth, w, h, blur, false);
    }
    Image image(w, h);
    for (size_t i = 0; i < depth.size(); i++) {
        float t = std::clamp((depth[i] - .04f) / .92f, 0.f, 1.f);
        uint8_t g = uint8_t(255 * t * t * (3 - 2 * t) + .5f);
        uint8_t *p = &image.pixels[4 * i];
        p[0] = p[1] = p[2] = g;
        p[3] = 255;
    }
    return image;
}

// The red channel of image as grey bytes with the top row first, as stbi_load reads a grey file: the
// depthPixels that the book's GetNormals(depthPixels, w, h, 1) takes (sec. 15.6).
inline std::vector<unsigned char> GreyTopRowFirst(const Image &image) {
    std::vector<unsigned char> grey(size_t(image.width) * image.height);
    for (int y = 0; y < image.height; y++)
        for (int x = 0; x < image.width; x++)
            grey[size_t(image.height - 1 - y) * image.width + x] = image.At(x, y)[0];
    return grey;
}

}  // namespace abinitio::kit
