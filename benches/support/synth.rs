//! A synthetic but realistic RSL shader of a chosen size, for the front-end benchmarks (and the
//! test that checks it is valid). It mixes what real shader libraries contain: macros with
//! arguments, helper functions with loops and conditionals, noise, lighting loops and a long
//! shader body.

/// Builds a shader of at least `min_lines` lines.
pub fn synth_shader(min_lines: usize) -> String {
    let mut s = String::new();
    s.push_str(
        "/* synthetic benchmark shader */\n\
         #define SQR(x) ((x) * (x))\n\
         #define LERP(a, b, t) ((a) + ((b) - (a)) * (t))\n\
         #define OCTAVES 6\n\
         #pragma annotation \"bench\" \"synthetic\"\n\n",
    );
    let mut k = 0;
    while s.lines().count() + 40 < min_lines {
        s.push_str(&helper_function(k));
        k += 1;
    }
    s.push_str("surface synth(float Ka = 1, Kd = 0.5, Ks = 0.5; float roughness = 0.1;\n");
    s.push_str("              color specularcolor = 1; string mapname = \"\";)\n{\n");
    s.push_str("    normal Nf = faceforward(normalize(N), I);\n");
    s.push_str("    vector V = -normalize(I);\n");
    s.push_str("    color acc = 0;\n");
    for i in 0..k {
        s.push_str(&format!("    acc += helper{i}(P * {}.5, s, t, {i});\n", i % 7 + 1));
    }
    s.push_str(
        "    color Cspec = 0;\n\
         \x20   illuminance(P, Nf, PI / 2) {\n\
         \x20       vector Ln = normalize(L);\n\
         \x20       Cspec += Cl * specularbrdf(Ln, Nf, V, roughness);\n\
         \x20   }\n\
         \x20   Oi = Os;\n\
         \x20   Ci = Os * (Cs * acc * (Ka * ambient() + Kd * diffuse(Nf)) + specularcolor * Ks * Cspec);\n\
         }\n",
    );
    s
}

fn helper_function(k: usize) -> String {
    format!(
        "color helper{k}(point p; float ss, tt; uniform float seed)\n\
         {{\n\
         \x20   uniform float i;\n\
         \x20   float sum = 0, amp = 1, freq = {f}.0;\n\
         \x20   point pp = p;\n\
         \x20   for (i = 0; i < OCTAVES; i += 1) {{\n\
         \x20       sum += amp * (2 * float noise(pp * freq) - 1);\n\
         \x20       amp *= 0.5;\n\
         \x20       freq *= 2.17;\n\
         \x20   }}\n\
         \x20   float d = SQR(ss - 0.5) + SQR(tt - 0.5);\n\
         \x20   color c = color(LERP(0.2, 0.8, sum), 0.5 * d, seed / 10);\n\
         \x20   if (d < 0.25) {{\n\
         \x20       c *= smoothstep(0.0, 0.25, d);\n\
         \x20   }} else if (d < 0.5) {{\n\
         \x20       c = mix(c, color(1, 0, 0), 0.5);\n\
         \x20   }} else {{\n\
         \x20       c = color \"hsv\" (mod(sum, 1), 0.5, 0.5);\n\
         \x20   }}\n\
         \x20   float j = 0;\n\
         \x20   while (j < 3) {{\n\
         \x20       c += 0.01 * cellnoise(pp + j);\n\
         \x20       j += 1;\n\
         \x20   }}\n\
         \x20   vector dir = vtransform(\"world\", vector(1, 0, 0));\n\
         \x20   float facing = normalize(dir) . vector(0, 0, 1);\n\
         \x20   c *= (facing > 0) ? 1 : 0.5;\n\
         \x20   return c;\n\
         }}\n\n",
        f = k % 5 + 1
    )
}
