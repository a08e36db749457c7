// Lighting shared by the figure (mesh.frag) and the ground (ground.frag), in linear RGB, world
// frame. Compiled with SHADOWS defined to 0 or 1: llvmpipe runs both sides of a branch, so a
// switch that does not change within a Renderer is a compile-time one.
uniform vec3 uKeyDirection;   // unit, from the surface towards the key light
uniform vec3 uKeyRadiance;
uniform vec3 uFillDirection;  // unit, towards the fill light (casts no shadow)
uniform vec3 uFillRadiance;
uniform vec3 uSkyAmbient;     // hemisphere term: light from above ...
uniform vec3 uGroundAmbient;  // ... and bounced from below
uniform vec3 uCameraPosition;
uniform vec3 uViewDirection;  // unit, where the camera looks (orthographic: the same for every pixel)
uniform bool uOrthographic;

#if SHADOWS
uniform sampler2DShadow uShadowMap;  // depth compare, bilinear (2x2 PCF per tap), border = lit
uniform mat4 uShadowMatrix;          // world -> shadow texture coordinates and depth, all in [0, 1]
uniform float uShadowNormalOffset;   // metres: receivers are pushed along their normal
uniform vec2 uShadowTexel;           // 1 / shadow map size

float keyVisibility(vec3 position, vec3 normal) {
  // Push the lookup along the normal (more at grazing light) instead of a large depth bias: no
  // acne on lit faces, and no peter-panning where the figure touches the ground.
  float grazing = 1.0 - clamp(dot(normal, uKeyDirection), 0.0, 1.0);
  vec3 p = position + normal * uShadowNormalOffset * (0.5 + grazing);
  vec3 s = (uShadowMatrix * vec4(p, 1.0)).xyz;
  // Four bilinear compares on the diagonals: a smooth tent about four texels wide, fixed (no
  // noise), so frames are reproducible.
  vec2 d = uShadowTexel;
  return 0.25 * (texture(uShadowMap, vec3(s.xy + vec2(-d.x, -d.y), s.z)) +
                 texture(uShadowMap, vec3(s.xy + vec2(d.x, -d.y), s.z)) +
                 texture(uShadowMap, vec3(s.xy + vec2(-d.x, d.y), s.z)) +
                 texture(uShadowMap, vec3(s.xy + vec2(d.x, d.y), s.z)));
}
#else
float keyVisibility(vec3 position, vec3 normal) { return 1.0; }
#endif

vec3 viewVector(vec3 position) {
  return uOrthographic ? -uViewDirection : normalize(uCameraPosition - position);
}

// Lambert diffuse plus normalised Blinn-Phong specular with Schlick's Fresnel (f0 = 0.04: a
// dielectric, like painted metal or plastic).
vec3 directLight(vec3 albedo, vec3 n, vec3 v, vec3 l, vec3 radiance, float shininess, float f0) {
  float nl = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float nh = max(dot(n, h), 0.0);
  float fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(v, h), 0.0), 5.0);
  float specular = fresnel * (shininess + 8.0) / 8.0 * pow(nh, shininess);
  return radiance * nl * (albedo * (1.0 - fresnel) + vec3(specular));
}

// Key (with its shadow) and fill lights plus the sky/ground hemisphere.
vec3 shade(vec3 albedo, vec3 n, vec3 position, float shininess, float f0) {
  vec3 v = viewVector(position);
  vec3 color = albedo * mix(uGroundAmbient, uSkyAmbient, 0.5 + 0.5 * n.z);
  color += keyVisibility(position, n) * directLight(albedo, n, v, uKeyDirection, uKeyRadiance, shininess, f0);
  color += directLight(albedo, n, v, uFillDirection, uFillRadiance, shininess, f0);
  return color;
}

// The material program's lighting (mesh.frag with MATERIAL 1): glTF's metallic-roughness mapped
// onto the lights above (docs/scene-format.md, Meshes). The specular colour f0 goes from the
// dielectric 0.04 to the albedo as metallic goes to 1, and the direct lights' diffuse fades by
// (1 - metallic); the hemisphere term keeps the albedo, standing in for the rough reflection of
// the surroundings that a metal shows and this renderer has no environment for. With metallic 0
// this is shade() with the same shininess.
vec3 directLightMetal(vec3 albedo, vec3 n, vec3 v, vec3 l, vec3 radiance, float shininess, vec3 f0,
                      float diffuse) {
  float nl = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float nh = max(dot(n, h), 0.0);
  vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(v, h), 0.0), 5.0);
  vec3 specular = fresnel * (shininess + 8.0) / 8.0 * pow(nh, shininess);
  return radiance * nl * (diffuse * albedo * (1.0 - fresnel) + specular);
}

vec3 shadeMetal(vec3 albedo, vec3 n, vec3 position, float shininess, float metallic) {
  vec3 v = viewVector(position);
  vec3 f0 = mix(vec3(0.04), albedo, metallic);
  float diffuse = 1.0 - metallic;
  vec3 color = albedo * mix(uGroundAmbient, uSkyAmbient, 0.5 + 0.5 * n.z);
  color += keyVisibility(position, n) *
           directLightMetal(albedo, n, v, uKeyDirection, uKeyRadiance, shininess, f0, diffuse);
  color += directLightMetal(albedo, n, v, uFillDirection, uFillRadiance, shininess, f0, diffuse);
  return color;
}
