// Sets Ol: a gang form gives only L and Cl.
light sets_ol(float intensity = 1;)
{
    illuminate(point "camera" (0, 0, 0)) {
        Cl = intensity;
        Ol = 0.5;
    }
}
