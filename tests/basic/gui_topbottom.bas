' TOPBOTTOM(w, n...): the firmware's MAX/MIN helper (fun_max_min): A... = max
PRINT TOPBOTTOM(A, 3, 9, -2); TOPBOTTOM(I, 3, 9, -2); TOPBOTTOM(AX, 1.5)
PRINT TOPBOTTOM(A) < -3E38; TOPBOTTOM(Z) > 3E38
