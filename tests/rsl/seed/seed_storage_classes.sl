/*
 * seed_storage_classes: the seed's variable classes (section 6.1.3) in one shader object:
 * a uniform loop counter, a varying color, and a constant member set once in construct().
 * Exercises: `uniform`, `varying` and `constant` declarations, uniform -> varying
 * assignment (legal), a uniform counter in a while loop.
 * Expected: i ends at 10, so Ci = (10/10, 10/10, 10/10) * (3/3) = (1, 1, 1).
 * Fixes against the seed: `varying color t` is named tc (t is the predefined texture
 * coordinate).
 */
class seed_storage_classes()
{
    constant float m_three;

    public void construct()
    {
        m_three = 3;
    }

    public void surface(output color Ci, Oi)
    {
        uniform float i = 0;
        varying color tc;

        while (i < 10) {
            i = i + 1;
        }
        tc = i / 10;          /* uniform into varying: always fine */
        Ci = tc * (m_three / 3);
        Oi = 1;
    }
}
