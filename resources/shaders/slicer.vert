#version 330 core
// The slicer back-end's proxy polygons: view-aligned slices of the volume box, in its frame.
layout(location = 0) in vec3 position;
uniform mat4 viewProj;
out vec3 volumePos;
void main() {
    volumePos = position;
    gl_Position = viewProj * vec4(position, 1.0);
}
