"""The command line run inside a test: exit code, stdout and stderr."""

from rotormbs.cli import main


def cli(capsys, args):
    """Exit code, stdout and stderr of the command line (argparse's refusals exit)."""
    try:
        code = main(args)
    except SystemExit as done:
        code = done.code
    captured = capsys.readouterr()
    return code, captured.out, captured.err
