/*
 * shader_params: shader parameter lists: groups of names sharing a type, explicit uniform
 * and varying parameters, parameters of every type with space-qualified defaults, array
 * parameters (unsized with a list, sized), output parameters (uniform by default and
 * varying), a default that joins string literals, and a last parameter with no `;`.
 * Exercises: every form of shader formals.
 * Expected with the defaults: Ci = (1, 0.5, 0.25) * 1.75 = (1.75, 0.875, 0.4375),
 * Oi = (1, 0, 1); coverage = 5; aov_diffuse = (1, 1, 1).
 */
surface shader_params(
    float Ka = 1, Kd = 0.5, Ks = 0.25;
    uniform float count = 3;
    varying float weight = 1;
    color tint = color(1, 0.5, 0.25), shade = 0;
    point origin = point "world" (0, 0, 0);
    vector up = vector "object" (0, 1, 0);
    normal facing = normal "world" (0, 0, -1);
    matrix frame = matrix "shader" 1;
    string mapname = "default" ".tex";
    float weights[] = { 1, 2 };
    float fixed[3] = { 1, 2, 3 };
    color palette[2] = { color(1, 0, 0), color(0, 0, 1) };
    string names[2] = { "a", "b" };
    output float coverage = 0;
    output varying color aov_diffuse = 0;
    float last = 1
    )
{
    coverage = arraylength(weights) + arraylength(fixed);
    aov_diffuse = Cs * weight;
    float unused = length(origin) + length(up) + length(facing) + comp(frame, 0, 0)
                   + count + last + (mapname == "default.tex" ? 1 : 0)
                   + (names[1] == "b" ? 1 : 0);
    Ci = tint * (Ka + Kd + Ks) + shade * unused;
    Oi = palette[0] + palette[1];
}
