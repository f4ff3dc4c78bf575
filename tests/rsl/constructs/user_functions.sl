/*
 * user_functions: user functions named like renderer-specific shadeops (raylevel,
 * isshadowray, shadingnormal), which a user definition provides, and one helper
 * overloaded four times on its argument types and count.
 * Exercises: user definitions of names that are not standard builtins, overloads on
 * argument type and on argument count.
 * Expected: raylevel() = 0, isshadowray() = 0, shadingnormal(N) = Nf (unit, facing the
 * eye); helper(2) = 4, helper(color 1) = (0.5,0.5,0.5), helper(point(1,2,3)) = 3,
 * helper(2, 3) = 5: Ci = (4, 3, 5), Oi = (0.5, 0.5, 0.5) + 0 = (0.5, 0.5, 0.5).
 */
float raylevel() { return 0; }
float isshadowray() { return 0; }
normal shadingnormal(normal Nn) { return faceforward(normalize(Nn), I); }

float helper(float x) { return x * 2; }
color helper(color c) { return c * 0.5; }
float helper(point p) { return zcomp(p); }
float helper(float a, b) { return a + b; }

surface user_functions()
{
    normal Nf = shadingnormal(N);
    float level = raylevel() + isshadowray();
    Ci = color(helper(2), helper(point(1, 2, 3)), helper(2, 3));
    Oi = helper(color(1, 1, 1)) + level + (length(Nf) - 1);
}
