/* A spot light: illuminate with a cone (L inside the body is the light's own global). */
light illuminate_cone(float intensity = 1; color lightcolor = 1;
                      point from = point "shader" (0, 0, 0);
                      point to = point "shader" (0, 0, 1);
                      float coneangle = radians(30))
{
    uniform vector axis = normalize(to - from);
    illuminate(from, axis, coneangle) {
        Cl = intensity * lightcolor / (L . L);
    }
}
