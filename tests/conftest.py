"""Shared pytest options: ``--update-goldens`` rewrites golden files."""


def pytest_addoption(parser):
    parser.addoption("--update-goldens", action="store_true", help="rewrite the committed golden outputs")
