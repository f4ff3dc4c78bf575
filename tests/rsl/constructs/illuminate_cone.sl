/*
 * illuminate_cone: a light using the oriented illuminate(position, axis, angle): points
 * outside the cone around `axis` get no light from it; the body is a single statement.
 * Exercises: illuminate(P, axis, angle) with a statement body, radians() in a default.
 * Expected on the canonical grid (every Ps = (u, v, 1) lies within 60 degrees of +z,
 * since u*u + v*v <= 2 < tan(60)^2 = 3): Cl = (1, 1, 1).
 */
light illuminate_cone(
    float intensity = 1;
    point from = point "shader" (0, 0, 0);
    vector axis = vector "shader" (0, 0, 1);
    float angle = radians(60);)
{
    illuminate(from, axis, angle)
        Cl = intensity;
}
