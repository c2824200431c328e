#include "gl_scene.hpp"

#include <cstdio>
#include <stdexcept>
#include <variant>

namespace compare {

namespace {

using softlight::DirectionalLight;
using softlight::PointLight;
using softlight::SpotLight;

void set_light(const GlApi& gl, GLenum id, const softlight::LightColors& c) {
  const GLfloat ambient[] = {c.ambient.x, c.ambient.y, c.ambient.z, 1};
  const GLfloat diffuse[] = {c.diffuse.x, c.diffuse.y, c.diffuse.z, 1};
  const GLfloat specular[] = {c.specular.x, c.specular.y, c.specular.z, 1};
  gl.Lightfv(id, GL_AMBIENT, ambient);
  gl.Lightfv(id, GL_DIFFUSE, diffuse);
  gl.Lightfv(id, GL_SPECULAR, specular);
}

void set_attenuation(const GlApi& gl, GLenum id, const softlight::Attenuation& a) {
  gl.Lightf(id, GL_CONSTANT_ATTENUATION, a.constant);
  gl.Lightf(id, GL_LINEAR_ATTENUATION, a.linear);
  gl.Lightf(id, GL_QUADRATIC_ATTENUATION, a.quadratic);
}

// Issues the light with the modelview holding the view matrix, so GL stores its
// position and spot direction in eye space, as the C++ API's renderer does.
void issue_light(const GlApi& gl, GLenum id, const softlight::Light& light) {
  gl.Enable(id);
  if (const auto* d = std::get_if<DirectionalLight>(&light)) {
    // GL's w = 0 position points towards the light: against the travel direction.
    const GLfloat position[] = {-d->direction.x, -d->direction.y, -d->direction.z, 0};
    gl.Lightfv(id, GL_POSITION, position);
    set_light(gl, id, d->color);
  } else if (const auto* p = std::get_if<PointLight>(&light)) {
    const GLfloat position[] = {p->position.x, p->position.y, p->position.z, 1};
    gl.Lightfv(id, GL_POSITION, position);
    set_light(gl, id, p->color);
    set_attenuation(gl, id, p->attenuation);
  } else if (const auto* s = std::get_if<SpotLight>(&light)) {
    const GLfloat position[] = {s->position.x, s->position.y, s->position.z, 1};
    const GLfloat direction[] = {s->direction.x, s->direction.y, s->direction.z};
    gl.Lightfv(id, GL_POSITION, position);
    gl.Lightfv(id, GL_SPOT_DIRECTION, direction);
    gl.Lightf(id, GL_SPOT_CUTOFF, s->cutoff_degrees);
    gl.Lightf(id, GL_SPOT_EXPONENT, s->exponent);
    set_light(gl, id, s->color);
    set_attenuation(gl, id, s->attenuation);
  }
}

void issue_material(const GlApi& gl, const softlight::Material& m) {
  const GLfloat ambient[] = {m.ambient.x, m.ambient.y, m.ambient.z, 1};
  const GLfloat diffuse[] = {m.diffuse.x, m.diffuse.y, m.diffuse.z, m.diffuse.w};
  const GLfloat specular[] = {m.specular.x, m.specular.y, m.specular.z, 1};
  const GLfloat emission[] = {m.emission.x, m.emission.y, m.emission.z, 1};
  gl.Materialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  gl.Materialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
  gl.Materialf(GL_FRONT_AND_BACK, GL_SHININESS, m.shininess);
}

GLuint compile(const GlApi& gl, GLenum type, const std::string& source) {
  const GLuint shader = gl.CreateShader(type);
  const GLchar* text = source.c_str();
  gl.ShaderSource(shader, 1, &text, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, kGlCompileStatus, &ok);
  if (!ok) {
    GLint length = 0;
    gl.GetShaderiv(shader, kGlInfoLogLength, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw std::runtime_error("shader does not compile: " + log + "\n" + source);
  }
  return shader;
}

std::string index_text(std::size_t i) { return std::to_string(i); }

}  // namespace

std::string vertex_shader_source() {
  // Eye-space position and normal for the fragment stage; the normal is normalized here
  // as GL_NORMALIZE does per vertex, and again per pixel after interpolation.
  return "#version 110\n"
         "varying vec3 v_normal;\n"
         "varying vec3 v_position;\n"
         "void main() {\n"
         "  v_position = (gl_ModelViewMatrix * gl_Vertex).xyz;\n"
         "  v_normal = normalize(gl_NormalMatrix * gl_Normal);\n"
         "  gl_Position = ftransform();\n"
         "}\n";
}

std::string fragment_shader_source(const BenchScene& scene) {
  // GL 2.1 section 2.14.1 with the state this program sets: infinite viewer (V = +z),
  // Blinn-Phong, one-sided, single colour, no colour material. Each term uses GL's
  // built-in uniforms, which track glLight / glMaterial / glLightModel:
  //   sceneColor = e_m + a_m * a_scene,  FrontLightProduct[i] = material * light.
  // The specular factor f_i is 1 only where N.L > 0, as in Mesa's fixed-function code.
  // Directional-light positions and spot directions are unit vectors in eye space
  // (scenes.hpp gives unit directions, the view matrix is a rotation), so they are used
  // without renormalizing; halfVector is GL's normalize(L + (0, 0, 1)) for such lights.
  std::string s =
      "#version 110\n"
      "varying vec3 v_normal;\n"
      "varying vec3 v_position;\n"
      "void main() {\n"
      "  vec3 n = normalize(v_normal);\n"
      "  vec4 c = gl_FrontLightModelProduct.sceneColor;\n"
      "  vec3 l; vec3 h; vec3 to_light; float d; float ndl; float att; float cs;\n";
  for (std::size_t k = 0; k < scene.lights.size(); ++k) {
    const std::string i = index_text(k);
    const std::string src = "gl_LightSource[" + i + "]";
    const softlight::Light& light = scene.lights[k];
    if (std::holds_alternative<DirectionalLight>(light)) {
      s += "  l = " + src + ".position.xyz;\n";
      s += "  h = " + src + ".halfVector.xyz;\n";
      s += "  att = 1.0;\n";
    } else {
      s += "  to_light = " + src + ".position.xyz - v_position;\n";
      s += "  d = length(to_light);\n";
      s += "  l = to_light / d;\n";
      s += "  h = normalize(l + vec3(0.0, 0.0, 1.0));\n";
      s += "  att = 1.0 / (" + src + ".constantAttenuation + " + src + ".linearAttenuation * d + " + src +
           ".quadraticAttenuation * d * d);\n";
      if (const auto* spot = std::get_if<SpotLight>(&light); spot && spot->cutoff_degrees != 180.0f) {
        s += "  cs = dot(-l, " + src + ".spotDirection);\n";
        if (spot->exponent != 0.0f)
          s += "  att *= cs >= " + src + ".spotCosCutoff ? pow(max(cs, 0.0), " + src + ".spotExponent) : 0.0;\n";
        else
          s += "  att *= cs >= " + src + ".spotCosCutoff ? 1.0 : 0.0;\n";
      }
    }
    s += "  ndl = dot(n, l);\n";
    s += "  c += att * (gl_FrontLightProduct[" + i + "].ambient + max(ndl, 0.0) * gl_FrontLightProduct[" + i +
         "].diffuse + (ndl > 0.0 ? pow(max(dot(n, h), 0.0), gl_FrontMaterial.shininess) : 0.0) * "
         "gl_FrontLightProduct[" + i + "].specular);\n";
  }
  s += "  gl_FragColor = vec4(clamp(c.rgb, 0.0, 1.0), gl_FrontMaterial.diffuse.a);\n";
  s += "}\n";
  return s;
}

GlScene::GlScene(const GlApi& gl, const BenchScene& scene, PixelLighting pixel_lighting)
    : gl_(gl), width_(scene.width), height_(scene.height) {
  const std::size_t bytes = static_cast<std::size_t>(width_) * height_ * 4;
  color_.assign(bytes, 0);
  readback_.assign(bytes, 0);
  context_ = gl.osmesa.CreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_) throw std::runtime_error(gl.path + ": OSMesaCreateContextExt failed");
  if (!gl.osmesa.MakeCurrent(context_, color_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error(gl.path + ": OSMesaMakeCurrent failed");

  gl.Viewport(0, 0, width_, height_);
  gl.MatrixMode(GL_PROJECTION);
  const softlight::Mat4 clip_from_eye =
      scene.camera.clip_from_eye(static_cast<float>(width_) / static_cast<float>(height_));
  gl.LoadMatrixf(&clip_from_eye.m[0][0]);
  gl.MatrixMode(GL_MODELVIEW);
  const softlight::Mat4 eye_from_world = scene.camera.eye_from_world();
  gl.LoadMatrixf(&eye_from_world.m[0][0]);

  gl.ClearColor(scene.background.x, scene.background.y, scene.background.z, scene.background.w);
  gl.ClearDepth(1.0);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Enable(GL_LIGHTING);
  gl.Enable(GL_NORMALIZE);
  const GLfloat ambient[] = {scene.ambient.x, scene.ambient.y, scene.ambient.z, 1};
  gl.LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  gl.LightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
  if (scene.lights.size() > 8) throw std::runtime_error("GL has 8 lights; the scene has more");
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    issue_light(gl, GL_LIGHT0 + static_cast<GLenum>(i), scene.lights[i]);

  if (!scene.per_pixel) {
    gl.ShadeModel(GL_SMOOTH);
  } else if (pixel_lighting == PixelLighting::kPhongWin) {
    gl.ShadeModel(GL_PHONG_WIN);
  } else {
    if (!gl.has_glsl()) throw std::runtime_error(gl.path + ": no GLSL entry points");
    gl.ShadeModel(GL_SMOOTH);
    const GLuint vs = compile(gl, kGlVertexShader, vertex_shader_source());
    const GLuint fs = compile(gl, kGlFragmentShader, fragment_shader_source(scene));
    program_ = gl.CreateProgram();
    gl.AttachShader(program_, vs);
    gl.AttachShader(program_, fs);
    gl.LinkProgram(program_);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = 0;
    gl.GetProgramiv(program_, kGlLinkStatus, &ok);
    if (!ok) {
      std::string log(4096, '\0');
      gl.GetProgramInfoLog(program_, static_cast<GLsizei>(log.size()), nullptr, log.data());
      throw std::runtime_error("program does not link: " + log);
    }
    gl.UseProgram(program_);
  }
  check("state");

  // Static geometry goes into display lists once; a frame replays them.
  list_count_ = static_cast<GLsizei>(scene.meshes.size()) + 1;
  first_list_ = gl.GenLists(list_count_);
  gl.EnableClientState(GL_VERTEX_ARRAY);
  gl.EnableClientState(GL_NORMAL_ARRAY);
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const softlight::Mesh& mesh = *scene.meshes[i];
    gl.VertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    gl.NormalPointer(GL_FLOAT, 0, mesh.normals.data());
    gl.NewList(first_list_ + static_cast<GLuint>(i), GL_COMPILE);
    gl.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, mesh.indices.data());
    gl.EndList();
  }
  gl.DisableClientState(GL_VERTEX_ARRAY);
  gl.DisableClientState(GL_NORMAL_ARRAY);
  scene_list_ = first_list_ + static_cast<GLuint>(scene.meshes.size());
  gl.NewList(scene_list_, GL_COMPILE);
  for (const Instance& instance : scene.instances) {
    gl.PushMatrix();
    gl.MultMatrixf(&instance.world_from_model.m[0][0]);
    issue_material(gl, instance.material);
    gl.CallList(first_list_ + static_cast<GLuint>(instance.mesh));
    gl.PopMatrix();
  }
  gl.EndList();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  check("display lists");
}

GlScene::~GlScene() {
  if (first_list_) gl_.DeleteLists(first_list_, list_count_);
  if (program_) {
    gl_.UseProgram(0);
    gl_.DeleteProgram(program_);
  }
  gl_.osmesa.MakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  if (context_) gl_.osmesa.DestroyContext(context_);
}

void GlScene::frame() {
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_.CallList(scene_list_);
  gl_.Finish();
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
}

void GlScene::check(const char* step) const {
  const GLenum error = gl_.GetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", error);
    throw std::runtime_error(gl_.path + ": GL error " + code + " at " + step);
  }
}

std::string GlScene::renderer() const {
  auto text = [&](GLenum name) {
    const GLubyte* s = gl_.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_RENDERER) + ", " + text(GL_VERSION);
}

}  // namespace compare
