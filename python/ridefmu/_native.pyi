"""Type stubs of the native module: the tool's commands, run in this process."""

from typing import List

class ModelError(ValueError):
    """A model file (or dict) that cannot be made into a model."""

    file: str
    line: int
    column: int
    message: str

def run(argv: List[str]) -> List[str]: ...
def main(argv: List[str]) -> int: ...
def models() -> List[str]: ...
def set_fmu_folder(path: str) -> None: ...
def toml_from_json(json: str) -> str: ...
