! A small fretting-fatigue driver: the paper's case (gamma = 0.5,
! Q-bar = 0.31e-5) in growing blocks of cycles; after every report N it reads
! sigma_xx, q and s along the surface and evaluates the Ruiz damage parameter
! sigma_xx^+ q s (sigma_xx taken where tensile), printing where its maximum
! sits and its value. Dimensionless units of the paper (mu = 0.5 assumed):
! lengths in R; sigma_xx in pi E*/2, q in pi mu E*/2, s in mu R, so the
! Ruiz value printed is F2 / ((pi E*/2)^2 mu^2 R). From N of about 1e5 on
! the maximum sits at the stick-slip boundary x = +-c*, where the stresses
! are singular and the mesh does not resolve them: there its value changes
! with the mesh (more nodes) and is no limit; the row says so.
program ruiz
  use, intrinsic :: iso_c_binding, only: c_double
  use fretwear
  implicit none
  integer, parameter :: npts = 801
  real(c_double) :: x(npts), sig(npts), q(npts), s(npts), damage(npts)
  real(c_double) :: reports(5) = [0.0d0, 1.0d3, 1.0d4, 1.0d5, 1.0d6]
  real(c_double) :: N, dN, a, cstar
  type(fw_params_t) :: prm
  type(fw_case_t) :: cs
  integer :: i, k, imax, ierr
  character(len=12) :: where

  call prm%create(FW_UNITS_DIMENSIONLESS)
  call prm%set(FW_P_BAR, 0.631d-5)
  call prm%set(FW_Q_BAR, 0.310d-5)
  call prm%set(FW_KW_BAR, 0.0495d0)
  call prm%set(FW_D_BAR, 0.002d0)
  call prm%set(FW_GAMMA, 0.5d0)
  call prm%set(FW_KAPPA_BAR, 1.1d0)
  call prm%set(FW_KT_BAR, 0.57d0)
  call prm%set(FW_MU, 0.5d0)
  call prm%set(FW_NODES, 200.0d0)
  call prm%set(FW_SCHEME, real(FW_SCHEME_BDF2, c_double))
  call cs%create(prm)
  cstar = cs%scalar(FW_SCALAR_C_STAR)
  write (*, '(a, es12.5, a)') 'c* = ', cstar, ' R'
  write (*, '(a)') 'lengths in R; Ruiz = sigma_xx q s in (pi E*/2) (pi mu E*/2) (mu R)'
  write (*, '(a10, 3a14, a)') 'N', 'a(N) [R]', 'x of max [R]', 'max Ruiz', '  where'
  dN = 1
  do k = 1, size(reports)
    do while (cs%scalar(FW_SCALAR_N) < reports(k))
      N = cs%scalar(FW_SCALAR_N)
      dN = min(max(1.0d0, 0.02d0 * N), 2 * dN, reports(k) - N)
      call cs%step_block(dN, ierr)
      do while (ierr == FW_ERR_STEP_REJECTED .or. ierr == FW_ERR_NO_CONVERGENCE)
        dN = dN / 2
        call cs%step_block(dN, ierr)
      end do
      if (ierr /= FW_OK) error stop 'step failed'
    end do
    a = cs%scalar(FW_SCALAR_A)
    x = [(-a + 2 * a * (i - 1) / real(npts - 1, c_double), i = 1, npts)]
    call cs%sigma_xx(x, sig)
    call cs%shear(x, q)
    call cs%slip(x, s)
    damage = max(sig, 0.0d0) * abs(q) * abs(s)
    imax = maxloc(damage, 1)
    ! within 3 sample spacings of +-c*: the unresolved band at c*
    where = ''
    if (abs(abs(x(imax)) - cstar) < 6 * a / (npts - 1)) where = '  at c*'
    write (*, '(f10.0, 3es14.5, a)') cs%scalar(FW_SCALAR_N), a, x(imax), &
      damage(imax), trim(where)
  end do
  write (*, '(a)') 'at c*: at the stick-slip boundary, where the stresses are singular:', &
    '  the value there is mesh-limited (it changes with the number of nodes), no limit'
  call cs%destroy()
  call prm%destroy()
end program
