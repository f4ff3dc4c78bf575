/* fill: a constant ambient light. */
light fill(float intensity = 0.08; color lightcolor = 1;)
{
    Cl = intensity * lightcolor;
}
