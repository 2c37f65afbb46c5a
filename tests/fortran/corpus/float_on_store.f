C     FLOAT ON STORE: one feature, prints  name => value
      I = 9
      X = I
      TYPE 10, X
   10 FORMAT($FLOAT => $F10.4)
      STOP
      END
