# Parts catalogue, part mesh generators (core library).
