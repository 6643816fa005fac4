#version 330 core
// Task 16.2: the fragment shader (§16.3). Lambertian reflection of one directional light:
// colour = albedo * (ambient + lightColour * max(0, n . l)), with n the interpolated normal made
// unit length again. Task 16.5: the part's id goes to output 1, the id buffer.
in vec3 worldNormal;

uniform vec3 albedo;         // linear RGB
uniform vec3 lightDirection; // unit, towards the light, world space
uniform vec3 lightColour;
uniform vec3 ambient;
uniform uint partId;

layout(location = 0) out vec4 fragColour;
layout(location = 1) out uint fragId;

void main() {
    vec3 n = normalize(worldNormal);
    float cosine = max(0.0, dot(n, lightDirection));
    fragColour = vec4(albedo * (ambient + lightColour * cosine), 1.0);
    fragId = partId;
}
