RESTORE nolabel
