# Writes OUT: a valid header and row, then a 5 MB line of digits and commas.
string(REPEAT "1234567,89," 4096 chunk)
string(REPEAT "${chunk}" 116 blob)
file(WRITE "${OUT}" "time,mag_x,mag_y,mag_z\n2022-10-12T09:00:00Z,1,2,3\n${blob}\n")
