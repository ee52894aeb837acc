"""Runs a command with its stderr on a pseudo-terminal (so that isatty(2) is true, as for a
person at a terminal) and its stdout on our stdout; writes what the terminal received to the
file named first. Exits with the command's exit code. Usage: stderr_on_pty.py OUT CMD ARGS..."""
import os
import pty
import subprocess
import sys


def main():
    out, command = sys.argv[1], sys.argv[2:]
    master, slave = pty.openpty()
    process = subprocess.Popen(command, stderr=slave)
    os.close(slave)  # the child holds the only other end: reads end when it exits
    received = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # EIO: the child closed the terminal
            break
        if not chunk:
            break
        received += chunk
    os.close(master)
    with open(out, "wb") as f:
        f.write(received)
    sys.exit(process.wait())


if __name__ == "__main__":
    main()
