#include "app/platform/headless_imgui.h"

#include <backends/imgui_impl_opengl3.h>

#include <algorithm>

namespace cliphud {

HeadlessImGui::HeadlessImGui() {
    ImGuiContext* previous = ImGui::GetCurrentContext();
    mContext = ImGui::CreateContext();
    ImGui::SetCurrentContext(mContext);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // never write imgui.ini into the user's folder
    io.LogFilename = nullptr;
    ImGui_ImplOpenGL3_Init("#version 450 core");
    ImGui::SetCurrentContext(previous);
}

HeadlessImGui::~HeadlessImGui() {
    ImGuiContext* previous = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(mContext);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(mContext);
    ImGui::SetCurrentContext(previous == mContext ? nullptr : previous);
}

ImDrawList& HeadlessImGui::begin(int width, int height, float deltaSeconds) {
    mPrevious = ImGui::GetCurrentContext();
    ImGui::SetCurrentContext(mContext);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(std::max(width, 1)), float(std::max(height, 1)));
    io.DeltaTime = std::max(deltaSeconds, 1e-4f);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    return *ImGui::GetBackgroundDrawList();
}

void HeadlessImGui::end(GLuint framebuffer, int width, int height) {
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ImGui::SetCurrentContext(mPrevious);
}

} // namespace cliphud
