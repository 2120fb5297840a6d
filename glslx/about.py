"""The package's version, in a module of its own so that the command line
and the SARIF writer read it without importing the package's lazy API."""

__version__ = "0.1.0"
