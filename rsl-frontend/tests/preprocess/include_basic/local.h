local_h
