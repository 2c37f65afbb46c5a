C     CONTINUATION: one feature, prints  name => value
      I = 1 +
     112 + 3
      TYPE 10, I
   10 FORMAT($CONTIN => $I5)
      STOP
      END
