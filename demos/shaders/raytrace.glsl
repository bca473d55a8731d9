// raytrace.glsl: the ray-tracing pixel shader of sec. 3.2 (RayTrace.glsl in the book).
// Each pixel sends a ray from the eye through itself into a room of six walls holding three spheres,
// finds the nearest hit analytically (RaySphere, RayPlane), shades it from one point light with a
// shadow ray (InShadow) and, at a mirror, follows the reflected ray (GLSL reflect); in the glass
// variant the ray refracts into and out of a sphere (GLSL refract). Edit and save this file while
// the demo runs: it is rebuilt within half a second (an error keeps the last good shader).
#version 410 core

// ----- application data
uniform vec4 spheres[3];                        // .xyz centre, .w radius
uniform vec4 planes[6];                         // p on a wall: dot(plane.xyz, p)+plane.w = 0, .xyz inward
uniform vec3 light;                             // point light
uniform float windowWidth, windowHeight;        // to map gl_FragCoord to a ray
uniform vec3 viewPoint = vec3(0, 1.9, -2.9);    // the eye
uniform vec3 viewDirection = vec3(0, -.7, 1);   // toward the screen's centre
uniform float fieldOfView = 58;                 // vertical, degrees
uniform int mode = 0;                           // 0: one mirror, 1: all spheres mirrors, 2: one glass sphere

out vec4 pColor;

// ----- materials: colours are constants of the shader (sec. 3.2)
const vec3 wallColors[6] = vec3[6](vec3(.80, .18, .15),   // left: red
                                   vec3(.20, .62, .25),   // right: green
                                   vec3(.78, .76, .72),   // floor: warm grey
                                   vec3(.92, .92, .92),   // ceiling: white
                                   vec3(.25, .42, .85),   // back: blue
                                   vec3(.95, .85, .20));  // front (behind the eye): yellow
const vec3 sphereColors[3] = vec3[3](vec3(.95, .55, .12),  // orange
                                     vec3(.85, .87, .90),  // the mirror: silver
                                     vec3(.55, .28, .85)); // purple
const int mirror = 1;              // the one reflective sphere (and the glass one in mode 2)
const float ambient = .28;         // light from everywhere, so shadows are dark but not black
const float glassIndex = 1.5;      // index of refraction
const int maxSegments = 6;         // the eye ray and up to five bounces (exercise 1)
const float epsilon = 1e-3;        // offset from a surface, so a new ray does not hit its own origin
const float bulbRadius = .06;      // the light drawn as a small bright ball

struct Ray {
    vec3 o, v;                     // origin, unit direction
};

struct Hit {
    float t;                       // distance along the ray
    vec3 p, n;                     // point, unit normal (outward for spheres, into the room for walls)
    int sphere;                    // index of the sphere, or -1 for a wall
    int wall;
};

// The ray from the eye through this pixel.
Ray RayDirection() {
    vec3 forward = normalize(viewDirection);
    vec3 right = normalize(cross(vec3(0, 1, 0), forward));  // +x on the right when looking along +z
    vec3 up = cross(forward, right);
    vec2 ndc = 2 * gl_FragCoord.xy / vec2(windowWidth, windowHeight) - 1;
    float h = tan(radians(fieldOfView) / 2);
    vec3 v = forward + h * (ndc.x * windowWidth / windowHeight * right + ndc.y * up);
    return Ray(viewPoint, normalize(v));
}

// The least positive distance at which the ray meets sphere s, or -1 (fig. 3-4).
float RaySphere(Ray ray, vec4 s) {
    vec3 q = ray.o - s.xyz;
    float vDot = dot(ray.v, q);
    float sq = vDot * vDot - dot(q, q) + s.w * s.w;
    if (sq < 0) return -1.;
    float root = sqrt(sq), a = -vDot - root;
    if (a < 0) a = -vDot + root;   // the ray starts inside the sphere
    return a >= 0 ? a : -1.;
}

// The distance at which the ray meets the front of a wall, or -1.
float RayPlane(Ray ray, vec4 plane) {
    float vn = dot(ray.v, plane.xyz);
    if (vn >= 0) return -1.;       // parallel, or seen from outside the room
    float a = -(dot(ray.o, plane.xyz) + plane.w) / vn;
    return a >= 0 ? a : -1.;
}

// The nearest sphere or wall along the ray.
Hit Nearest(Ray ray) {
    Hit h = Hit(1e30, vec3(0), vec3(0), -1, -1);
    for (int i = 0; i < 3; i++) {
        float a = RaySphere(ray, spheres[i]);
        if (a > 0 && a < h.t) h = Hit(a, vec3(0), vec3(0), i, -1);
    }
    for (int i = 0; i < 6; i++) {
        float a = RayPlane(ray, planes[i]);
        if (a > 0 && a < h.t) h = Hit(a, vec3(0), vec3(0), -1, i);
    }
    h.p = ray.o + h.t * ray.v;
    h.n = h.sphere >= 0 ? normalize(h.p - spheres[h.sphere].xyz)
        : h.wall >= 0   ? planes[h.wall].xyz
                        : vec3(0, 1, 0);
    return h;
}

bool IsGlass(int sphere) { return mode == 2 && sphere == mirror; }

// How much of the light reaches p: 0 behind an opaque sphere, some behind glass (a shadow ray).
float InShadow(vec3 p) {
    vec3 toLight = light - p;
    float d = length(toLight), visible = 1;
    Ray ray = Ray(p, toLight / d);
    for (int i = 0; i < 3; i++) {
        float a = RaySphere(ray, spheres[i]);
        if (a > 0 && a < d) visible *= IsGlass(i) ? .6 : 0.;
    }
    return visible;
}

// Ambient, diffuse and (for spheres) specular light at a hit seen along direction v.
vec3 Shade(Hit h, vec3 v) {
    vec3 color = h.sphere >= 0 ? sphereColors[h.sphere] : wallColors[h.wall];
    if (h.wall == 2 && mod(floor(h.p.x) + floor(h.p.z), 2) > .5)
        color *= .72;                // a checkered floor shows how mirrors and glass bend the rays
    vec3 l = normalize(light - h.p);
    float visible = InShadow(h.p + epsilon * h.n);
    float diffuse = max(dot(h.n, l), 0);
    float specular = h.sphere >= 0 ? pow(max(dot(reflect(l, h.n), v), 0), 60) : 0.;
    return ambient * color + visible * ((1 - ambient) * diffuse * color + .7 * specular);
}

// How much of a sphere's colour is reflected light (0 for walls and matte spheres).
float Reflectivity(Hit h) {
    if (h.sphere < 0) return 0.;
    if (h.sphere == mirror) return .85;
    return mode == 1 ? .65 : 0.;
}

// True when the ray passes through the light's bulb before distance t.
bool SeesBulb(Ray ray, float t) {
    float a = RaySphere(ray, vec4(light, bulbRadius));
    return a > 0 && a < t;
}

// Follows the eye ray through reflections and refractions, adding what each segment sees.
vec3 Trace(Ray ray) {
    vec3 color = vec3(0), weight = vec3(1);
    for (int segment = 0; segment < maxSegments; segment++) {
        Hit h = Nearest(ray);
        if (SeesBulb(ray, h.t)) return color + weight;
        bool last = segment == maxSegments - 1;
        if (IsGlass(h.sphere) && !last) {
            bool entering = dot(ray.v, h.n) < 0;
            vec3 n = entering ? h.n : -h.n;  // facing the ray
            vec3 refracted = refract(ray.v, n, entering ? 1 / glassIndex : glassIndex);
            if (refracted == vec3(0)) {      // total internal reflection
                ray = Ray(h.p + epsilon * n, reflect(ray.v, n));
                continue;
            }
            // Schlick's Fresnel term: the glass reflects more at grazing angles.
            float fresnel = .04 + .96 * pow(1 - abs(dot(ray.v, n)), 5);
            if (entering) {                  // one level of the reflection, shaded without further bounces
                Ray bounce = Ray(h.p + epsilon * n, reflect(ray.v, n));
                Hit b = Nearest(bounce);
                color += weight * fresnel * (SeesBulb(bounce, b.t) ? vec3(1) : Shade(b, -bounce.v));
                weight *= vec3(.92, .97, 1);  // a faint blue-green tint, as in window glass
            }
            weight *= 1 - fresnel;
            ray = Ray(h.p - epsilon * n, refracted);
            continue;
        }
        vec3 local = Shade(h, -ray.v);
        float r = last ? 0 : Reflectivity(h);
        color += weight * (1 - r) * local;
        if (r == 0) break;
        weight *= r * mix(vec3(1), sphereColors[h.sphere], .25);  // metals tint what they reflect
        ray = Ray(h.p + epsilon * h.n, reflect(ray.v, h.n));
    }
    return color;
}

void main() {
    pColor = vec4(clamp(Trace(RayDirection()), 0, 1), 1);
}
