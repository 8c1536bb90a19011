"""Text helpers for the one-line error messages of the file readers."""


def excerpt(line: str, limit: int = 80) -> str:
    """Return ``line`` quoted for an error message, cut to ``limit`` characters."""
    text = line.strip()
    return repr(text if len(text) <= limit else text[:limit] + '...')
