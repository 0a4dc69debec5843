# sedem_io: HDF5 + XDMF run output (filled by the io work)
