"""The sub-commands of ``rotormbs``, one module each with ``register(command)``; the values
they share are parsed in :mod:`rotormbs.commands.arguments`."""
