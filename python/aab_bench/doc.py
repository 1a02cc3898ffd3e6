"""The report being written: its lines, the targets the sections collect for the closing table,
and the figures one section hands to a later one (the routes' real-time factors to the headline)."""

from __future__ import annotations


class Doc:
    def __init__(self):
        self.lines: list[str] = []
        # (target, met: True/False/None when not resolved, figures)
        self.targets: list[tuple[str, bool | None, str]] = []
        self.facts: dict = {}

    def P(self, line: str = "") -> None:
        self.lines.append(line)

    def text(self) -> str:
        return "\n".join(self.lines) + "\n"
