// expect: error 7:9 illuminance loops cannot be nested
// nested_illuminance: an illuminance loop inside another one; the caret is at the inner one.
surface nested_illuminance()
{
    Ci = 0;
    illuminance(P) {
        illuminance(P) {
            Ci += Cl;
        }
    }
    Oi = Os;
}
