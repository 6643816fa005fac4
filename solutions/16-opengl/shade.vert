#version 330 core
// Task 16.2: the vertex shader (§16.3). Carries each vertex from object space to clip space
// (projection * view * model) and its normal to world space by the normal matrix; the world
// normal goes on to the fragment shader, interpolated across each triangle.
layout(location = 0) in vec3 position; // object space (attribute 0, Task 16.1)
layout(location = 1) in vec3 normal;   // object space (attribute 1)

uniform mat4 model;        // object to world
uniform mat4 view;         // world to camera (Task 16.3)
uniform mat4 projection;   // camera to clip (Task 16.3)
uniform mat3 normalMatrix; // object to world, for normals: inverse transpose of model's 3 x 3

out vec3 worldNormal;

void main() {
    vec4 world = model * vec4(position, 1.0);
    worldNormal = normalMatrix * normal;
    gl_Position = projection * view * world;
}
