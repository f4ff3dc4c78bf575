/* A varying loop that never ends: it stops at the loop cap (rsl_runtime::exec::LOOP_CAP). */
surface endless_loop(output varying float n = 0;)
{
    float i = 0;
    while (s >= 0) {
        i += 1;
    }
    n = i;
    Ci = 0;
    Oi = 1;
}
