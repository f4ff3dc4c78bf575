/* printf under a varying condition: one line per active point, in flat index order. */
surface printf_varying()
{
    if (s > 0.3 && t < 0.5)
        printf("point %f %f\n", s, t);
    else if (s < 0.1)
        printf("edge %f\n", t);
}
