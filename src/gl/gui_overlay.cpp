#include "gl/gui_overlay.h"

#include <vector>

#include "gl/gl_api.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "core/error.h"
#include "gl/window.h"

namespace radlab {

GuiOverlay::GuiOverlay(Window& window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini littering the working folder
  ImGui::StyleColorsDark();
  // The GLFW back end chains to the callbacks the Window installed before it, so radlab's own
  // input queue keeps receiving every event.
  auto* glfw_window = static_cast<GLFWwindow*>(window.native_handle());
  if (!ImGui_ImplGlfw_InitForOpenGL(glfw_window, true) || !ImGui_ImplOpenGL3_Init("#version 450")) {
    ImGui::DestroyContext();
    throw Error("ImGui", "cannot set up the GUI on this OpenGL context");
  }
}

GuiOverlay::~GuiOverlay() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void GuiOverlay::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void GuiOverlay::render() {
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool GuiOverlay::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool GuiOverlay::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

std::uintptr_t GuiOverlay::upload_texture(const Image8& image, std::uintptr_t texture) {
  GLuint name = static_cast<GLuint>(texture);
  if (name == 0) {
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  // Mutable storage, since a thumbnail may be re-made at another size.
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE,
               image.rgb.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  RADLAB_CHECK_GL("GuiOverlay::upload_texture");
  return name;
}

void GuiOverlay::delete_texture(std::uintptr_t texture) {
  const GLuint name = static_cast<GLuint>(texture);
  if (name != 0) glDeleteTextures(1, &name);
}

}  // namespace radlab
