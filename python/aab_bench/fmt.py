"""Number formats of the report's tables."""


def fmt_t(ns: float) -> str:
    """A time in nanoseconds, in the unit that reads best."""
    if ns >= 1e9:
        return f"{ns/1e9:.3g} s"
    if ns >= 1e6:
        return f"{ns/1e6:.3g} ms"
    if ns >= 1e3:
        return f"{ns/1e3:.3g} µs"
    return f"{ns:.3g} ns"


def tri(m, lo, hi, f=fmt_t) -> str:
    """`median (min – max)`."""
    return f"{f(m)} ({f(lo)} – {f(hi)})"


def us(x: float) -> str:
    return f"{x:.3g} µs"


def s_(x: float) -> str:
    return f"{x:.3g} s"
