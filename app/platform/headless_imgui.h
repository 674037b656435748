#pragma once
// Dear ImGui with its OpenGL3 backend inside whatever GL context is current and no platform
// backend: how `cliphud render` draws the same HUD draw lists the viewer draws (with no
// platform backend, io.DisplaySize and io.DeltaTime are set by hand). Owns its own ImGui context
// and restores the previously current one after each frame, so it can live beside the viewer's.
//
// Use: ImDrawList& list = imgui.begin(w, h); ...draw into list...; imgui.end(framebuffer, w, h);

#include <imgui.h>

#include <epoxy/gl.h>

namespace cliphud {

class HeadlessImGui {
public:
    HeadlessImGui();
    ~HeadlessImGui();
    HeadlessImGui(const HeadlessImGui&) = delete;
    HeadlessImGui& operator=(const HeadlessImGui&) = delete;

    // Starts a frame of width x height pixels; the returned list is drawn under any window.
    ImDrawList& begin(int width, int height, float deltaSeconds = 1.0f / 60.0f);
    // Renders the frame into framebuffer (blending over what is there).
    void end(GLuint framebuffer, int width, int height);

private:
    ImGuiContext* mContext = nullptr;
    ImGuiContext* mPrevious = nullptr;
};

} // namespace cliphud
