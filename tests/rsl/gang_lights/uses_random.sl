// random() in the loop: its seed comes from the grid.
light uses_random(float intensity = 1;)
{
    illuminate(point "camera" (0, 0, 0)) {
        Cl = intensity * random();
    }
}
