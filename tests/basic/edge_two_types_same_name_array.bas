DIM a%(2)
DIM a$(2)
