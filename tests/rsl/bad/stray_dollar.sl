// expect: error 5:10 unexpected character `$`
// stray_dollar: a `$` (not allowed in RSL names) in front of a name.
surface stray_dollar()
{
    Ci = $Cs;
    Oi = Os;
}
