C     WHOLE ARRAY IO: one feature, prints  name => value
      DIMENSION K(3)
      K(1) = 1
      K(2) = 2
      K(3) = 3
      TYPE 10, K
   10 FORMAT($WHOLE => $3I5)
      STOP
      END
