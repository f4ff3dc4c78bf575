// expect: error 5:5 `P` is read-only in a light shader
// readonly_global_light: an assignment to the global P in a light shader, where it is read-only.
light readonly_global_light(float intensity = 1;)
{
    P = point(0, 0, 0);
    illuminate(point "shader" (0, 0, 0)) {
        Cl = intensity;
    }
}
