"""Small statistics and output helpers the bench scripts share."""
import math
import pathlib


def mean_ci(xs):
    """Mean and the half-width of its 95% confidence interval (1.96 standard
    errors); (nan, nan) for no values, a zero half-width for one."""
    xs = list(xs)
    if not xs:
        return float("nan"), float("nan")
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, 0.0
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))
    return m, 1.96 * sd / math.sqrt(len(xs))


def median(xs):
    xs = sorted(xs)
    k = len(xs) // 2
    return xs[k] if len(xs) % 2 else (xs[k - 1] + xs[k]) / 2


def write_report(path, lines):
    """Joins the lines, writes them to `path` (making its folder) and prints them."""
    text = "\n".join(lines) + "\n"
    pathlib.Path(path).parent.mkdir(parents=True, exist_ok=True)
    pathlib.Path(path).write_text(text)
    print(text)
